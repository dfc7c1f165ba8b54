"""Every client call against the real dacrt-server (one server for the module's tests)."""

from __future__ import annotations

import asyncio
import hashlib
from pathlib import Path

import numpy as np
import pytest

import dacrt
from dacrt import JobState

from .conftest import long_job, tiny_job
from .scenes import write_quad_gltf, zip_folder


def test_methods_list_every_method_with_its_parameters(client: dacrt.Client) -> None:
    methods = {m.name: m for m in client.methods()}
    assert set(methods) == {"afra", "ours", "embree"}
    width = next(p for p in methods["ours"].parameters if p.name == "width")
    assert (width.default_value, width.minimum, width.maximum) == ("512", "1", "8192")


def test_scenes_have_the_builtin_cornell_box(client: dacrt.Client) -> None:
    scenes = {s.id: s for s in client.scenes()}
    assert scenes["cornell"].builtin
    cornell = client.scene("cornell")
    assert cornell.triangles > 0 and cornell.bounds.max.y > cornell.bounds.min.y


def test_upload_glb_is_content_addressed(client: dacrt.Client, bunny: Path) -> None:
    scene = client.upload_scene(bunny)
    assert scene.id == hashlib.sha256(bunny.read_bytes()).hexdigest()
    assert scene.name == "bunny.glb" and scene.triangles > 1000
    again = client.upload_scene(bunny, name="another name")
    assert again.id == scene.id and again.name == "bunny.glb"  # stored once, under its first name
    assert client.scene(scene.id).id == scene.id
    assert scene.id in {s.id for s in client.scenes()}


def test_upload_gltf_with_files_in_sub_folders_then_its_zip(client: dacrt.Client, tmp_path: Path) -> None:
    folder = tmp_path / "quad"
    folder.mkdir()
    gltf = write_quad_gltf(folder, with_texture=True)
    scene = client.upload_scene(gltf, name="quad")
    assert scene.name == "quad" and scene.triangles == 2
    assert any("missing.png" in w for w in scene.warnings), scene.warnings  # an image not there: a warning
    archive = client.upload_scene(zip_folder(folder, tmp_path / "quad.zip"))
    assert archive.id == scene.id  # the folder and its zip are the same scene
    client.delete_scene(scene.id)
    with pytest.raises(dacrt.NotFoundError):
        client.scene(scene.id)


def test_submit_wait_and_every_output(client: dacrt.Client, tmp_path: Path) -> None:
    job = client.submit(tiny_job(name="outputs", labels={"suite": "client"}))
    assert job.state in (JobState.QUEUED, JobState.RUNNING, JobState.SUCCEEDED)
    assert job.spec is not None and job.spec.width == 16 and job.spec.method == "ours"  # defaults filled in
    done = client.wait(job.id, progress=False)
    assert done.state is JobState.SUCCEEDED and done.progress.phase == "done" and done.progress.fraction == 1
    assert done.statistics is not None and done.statistics.rays > 0
    assert done.timings is not None and done.timings.render_ms > 0

    image = client.image(job.id)
    assert set(image.channels) >= {"R", "G", "B", "A"}
    assert image.channels["R"].shape == (16, 16) and image.channels["R"].dtype == np.float32
    assert image.attributes["dacrt/method"] == "ours" and image.attributes["dacrt/spp"] == 1
    saved = client.save_image(job.id, tmp_path / "out" / "x.exr")
    assert saved.read_bytes() == image.data

    png = client.preview(job.id)
    assert png.startswith(b"\x89PNG")
    assert client.preview(job.id, view="filmic", exposure=1.0).startswith(b"\x89PNG")

    stats = client.statistics(job.id)
    assert stats.format == "dacrt-render-statistics"
    assert stats.totals.rays == done.statistics.rays
    assert stats.totals.ray_box_tests > 0 and stats.job["method"] == "ours"


def test_idempotency_key_returns_the_same_job(client: dacrt.Client) -> None:
    first = client.submit(tiny_job(seed=7), idempotency_key="client-test-42")
    again = client.submit(tiny_job(seed=7), idempotency_key="client-test-42")
    assert first.id == again.id
    with pytest.raises(dacrt.ConflictError) as caught:
        client.submit(tiny_job(seed=8), idempotency_key="client-test-42")
    assert caught.value.status == 409
    client.wait(first.id, progress=False)


def test_a_reference_job_gives_the_error_against_its_image(client: dacrt.Client) -> None:
    reference = client.wait(client.submit(tiny_job(method="ours", spp=2)).id, progress=False)
    same = client.wait(client.submit(tiny_job(method="afra", spp=2, reference_job_id=reference.id)).id, progress=False)
    assert same.spec is not None and same.spec.reference_job_id == reference.id
    assert same.statistics is not None
    error = same.statistics.vs_reference
    assert error is not None and error.job_id == reference.id
    assert (error.rmse, error.relative_mse, error.psnr_db) == (0.0, 0.0, float("inf"))  # afra = ours exactly
    noisier = client.wait(client.submit(tiny_job(spp=1, seed=3, reference_job_id=reference.id)).id, progress=False)
    assert noisier.statistics is not None and noisier.statistics.vs_reference is not None
    assert noisier.statistics.vs_reference.rmse > 0
    with pytest.raises(dacrt.BadRequestError) as caught:
        client.submit(tiny_job(width=8, reference_job_id=reference.id))
    assert caught.value.field == "referenceJobId" and "same size" in caught.value.message


def test_jobs_lists_and_filters_in_pages(client: dacrt.Client) -> None:
    ids = [client.submit(tiny_job(name="paged", labels={"batch": "p1"}, seed=s)).id for s in range(3)]
    for job_id in ids:
        client.wait(job_id, progress=False)
    listed = client.jobs(name="paged", labels={"batch": "p1"})
    assert [j.id for j in listed] == list(reversed(ids))  # newest first
    assert len(list(client.iter_jobs(name="paged", page_size=1))) == 3  # three pages of one
    assert [j.id for j in client.jobs(limit=2, name="paged")] == list(reversed(ids))[:2]
    assert all(j.state is JobState.SUCCEEDED for j in client.jobs("succeeded", name="paged"))
    client.delete_job(ids[0])
    with pytest.raises(dacrt.NotFoundError):
        client.job(ids[0])


def test_cancel_a_running_job_and_requeue_it(client: dacrt.Client) -> None:
    job = client.submit(long_job(name="cancelled"))
    for update in client.watch(job.id):
        if update.state is JobState.RUNNING:
            break
    with pytest.raises(dacrt.FailedPreconditionError) as refused:
        client.delete_job(job.id)  # only a finished job can be deleted
    assert refused.value.field == "id"
    cancelled = client.cancel(job.id)
    assert cancelled.state in (JobState.CANCELLING, JobState.CANCELLED)
    with pytest.raises(dacrt.JobCancelledError) as caught:
        client.wait(job.id, progress=False)
    assert caught.value.job.state is JobState.CANCELLED
    with pytest.raises(dacrt.ConflictError):
        client.cancel(job.id)
    requeued = client.requeue(job.id)
    assert requeued.state is JobState.QUEUED or requeued.state is JobState.RUNNING
    client.cancel(job.id)
    assert client.wait(job.id, progress=False, raise_on_failure=False).state is JobState.CANCELLED


@pytest.mark.parametrize(
    ("fields", "cls", "field"),
    [
        ({"width": 0}, dacrt.BadRequestError, "width"),
        ({"spp": 70000}, dacrt.BadRequestError, "spp"),
        ({"bounces": -1}, dacrt.BadRequestError, "bounces"),
        ({"priority": 101}, dacrt.BadRequestError, "priority"),
        ({"labels": {"Bad Key": "x"}}, dacrt.BadRequestError, "labels"),
        ({"camera": {"index": 99}}, dacrt.NotFoundError, "camera.index"),
        ({"camera": {"pose": {"eye": {"x": 0, "y": 0, "z": 1}, "target": {"x": 0, "y": 0, "z": 1}}}},
         dacrt.BadRequestError, "camera.pose.target"),
        ({"scene_id": "f" * 64}, dacrt.NotFoundError, "sceneId"),
    ],
)
def test_refused_jobs_name_their_field(
    client: dacrt.Client, fields: dict[str, object], cls: type[dacrt.APIStatusError], field: str
) -> None:
    with pytest.raises(cls) as caught:
        client.submit(tiny_job(**fields))
    assert caught.value.field.startswith(field), caught.value
    assert caught.value.message and caught.value.code


def test_other_refusals(client: dacrt.Client, tmp_path: Path) -> None:
    with pytest.raises(dacrt.NotFoundError):
        client.job("0" * 32)
    with pytest.raises(dacrt.ConflictError) as caught:
        client.delete_scene("cornell")
    assert caught.value.code == "conflict"
    running = client.submit(long_job(name="not ready"))
    with pytest.raises(dacrt.NotReadyError) as not_ready:
        client.image(running.id)
    assert not_ready.value.code == "not_ready"
    client.cancel(running.id)
    folder = tmp_path / "broken"
    folder.mkdir()
    gltf = write_quad_gltf(folder)
    (folder / "data" / "quad.bin").unlink()  # a buffer that is not sent is refused, naming it
    with pytest.raises(dacrt.BadRequestError) as missing:
        client.upload_scene(gltf)
    assert "quad.bin" in missing.value.message
    with pytest.raises(ValueError, match="not a scene file"):
        client.upload_scene(Path(__file__))


def test_connection_errors_are_an_api_connection_error() -> None:
    from dacrt._server import free_port

    with dacrt.Client(f"http://127.0.0.1:{free_port()}", max_retries=0, timeout=2) as nowhere, \
            pytest.raises(dacrt.APIConnectionError):
        nowhere.scenes()


def test_async_client(server: dacrt.LocalServer) -> None:
    async def run() -> tuple[list[str], dacrt.Image]:
        async with dacrt.AsyncClient(server.url) as client:
            job = await client.submit(tiny_job(name="async"))
            states = [j.state.short async for j in client.watch(job.id)]
            await client.wait(job.id, progress=False)
            assert (await client.statistics(job.id)).totals.rays > 0
            assert (await client.job(job.id)).state is JobState.SUCCEEDED
            assert len(await client.jobs(name="async")) == 1
            assert "cornell" in {s.id for s in await client.scenes()}
            assert len(await client.methods()) == 3
            return states, await client.image(job.id)

    states, image = asyncio.run(run())
    assert states[-1] == "succeeded"
    assert image.width == 16
