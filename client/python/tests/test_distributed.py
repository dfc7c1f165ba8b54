"""dacrt.distributed on a real multi-node Ray cluster on this machine (ray.cluster_utils.Cluster: a head and two
worker nodes, one CPU each, all on 127.0.0.1): distributed renders equal the local dacrt-render of the same job,
`dacrt compare --ray` reports what a run on the server reports, a worker node killed mid-render loses nothing,
and failures name the task, its node and the program's message."""

from __future__ import annotations

import json
import os
import secrets
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

import dacrt
from dacrt.cli import app

from .scenes import write_animated_gltf, write_quad_gltf
from .test_compare import SCENE_SET

# Every Ray process of these tests binds to and talks to 127.0.0.1 only: Ray's single-machine mode (its default on
# macOS and Windows), read when ray is imported and inherited by the nodes it starts.
os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
# Ray's token authentication, as in docker/kubernetes/, with a token of this session: every node and driver of
# the tests (inheriting the environment) uses it, whatever ~/.ray/auth_token an earlier local Ray left behind.
os.environ["RAY_AUTH_MODE"] = "token"
os.environ["RAY_AUTH_TOKEN"] = secrets.token_hex(32)
ray = pytest.importorskip("ray", reason="the ray extra is not installed (pip install -e './client/python[ray]')")
cluster_utils = pytest.importorskip("ray.cluster_utils")

from dacrt import distributed  # noqa: E402  (needs ray)
from dacrt.distributed import TaskOptions  # noqa: E402

NODE = {"num_cpus": 1, "object_store_memory": 80 * 2**20}
#: The job of most tests: 64², 16 spp, cut into 8 tasks of 2 samples.
JOB = {"width": 64, "height": 64, "spp": 16, "bounces": 3, "seed": 7, "method": "ours"}


@pytest.fixture(scope="module")
def cluster() -> Iterator[Any]:
    """A head and two worker nodes; this test process is the driver."""
    made = cluster_utils.Cluster(initialize_head=True, head_node_args={**NODE, "include_dashboard": False})
    try:
        for _ in range(2):
            made.add_node(**NODE)
        made.wait_for_nodes()
        ray.init(address=made.address, log_to_driver=False)
        yield made
    finally:
        ray.shutdown()
        made.shutdown()


@pytest.fixture(scope="module")
def merge_binary() -> Path:
    try:
        return distributed.find_merge_program()
    except distributed.DistributedError as error:
        pytest.skip(f"{error}")


@pytest.fixture()
def options(render_binary: Path) -> TaskOptions:
    return TaskOptions(render_program=str(render_binary))


def _job_args(job: dict[str, Any]) -> list[str]:
    return [arg for key, value in job.items() for arg in (f"--{key}", str(value))]


def _local_render(render_binary: Path, scene: str, job: dict[str, Any], out: Path, *extra: str) -> Path:
    subprocess.run([str(render_binary), scene, *_job_args(job), "--threads", "1", "--out", str(out), *extra],
                   check=True, capture_output=True, timeout=300)  # fmt: skip
    return out


def assert_same_image(merged: Path, local: Path) -> None:
    """Every channel of every pixel within 1e-6 relative (dacrt-merge's guarantee for sample-range parts)."""
    a, b = dacrt.read_exr(merged), dacrt.read_exr(local)
    assert set(a.channels) == set(b.channels)
    for name in b.channels:
        np.testing.assert_allclose(a.channels[name], b.channels[name], rtol=1e-6, atol=0, err_msg=name)
    for key in ("dacrt/method", "dacrt/spp", "dacrt/bounces", "dacrt/seed", "dacrt/sceneHash"):
        assert a.attributes[key] == b.attributes[key], key


def _render(scene: str | Path, job: dict[str, Any], out: Path, options: TaskOptions, **kw: Any) -> Any:
    spec = dacrt.RenderJob.model_validate({"scene_id": str(scene), **job})
    return distributed.render(scene, spec, out, tasks=8, options=options, **kw)


# -- no cluster needed -----------------------------------------------------------------------------------------


def test_sample_ranges_cover_the_job_once() -> None:
    assert distributed.sample_ranges(16, 8) == [(2 * i, 2) for i in range(8)]
    ranges = distributed.sample_ranges(10, 4)
    assert ranges == [(0, 3), (3, 3), (6, 2), (8, 2)]
    with pytest.raises(ValueError, match=r"--tasks 9: between 1 and the job's 8"):
        distributed.sample_ranges(8, 9)


def test_scene_package_carries_a_gltf_with_its_files(tmp_path: Path) -> None:
    write_quad_gltf(tmp_path / "quad", with_texture=True)
    package = distributed.package_scene(tmp_path / "quad" / "scene.gltf")
    assert package.main == "scene.gltf" and set(package.files) == {"scene.gltf", "data/quad.bin"}  # png is absent
    assert distributed.package_scene("cornell").builtin
    with pytest.raises(distributed.SceneError, match=r"nowhere\.glb: no such file"):
        distributed.package_scene(tmp_path / "nowhere.glb")


def test_render_arguments_name_every_setting() -> None:
    job = dacrt.RenderJob(
        scene_id="x", width=8, spp=4, seed=3, threads=None, aovs=True,
        camera=dacrt.Camera(pose=dacrt.CameraPose(eye=dacrt.Vec3(x=0, y=1, z=3), target=dacrt.Vec3(),
                                                  fov_y_degrees=40)),
        environment=dacrt.Environment(radiance=dacrt.Radiance(x=1, y=0.5, z=0)),
    )  # fmt: skip
    assert distributed.render_arguments(job, threads=2) == [
        "--width", "8", "--spp", "4", "--seed", "3", "--threads", "2", "--eye", "0.0,1.0,3.0",
        "--target", "0.0,0.0,0.0", "--fov", "40.0", "--environment", "1.0,0.5,0.0", "--aovs",
    ]  # fmt: skip


def test_ray_render_refuses_the_services_options_and_absent_scenes_before_ray_starts() -> None:
    result = CliRunner().invoke(app, ["render", "cornell", "--ray", "auto", "--priority", "3"])
    assert result.exit_code == 2 and "--priority" in result.stderr
    result = CliRunner().invoke(app, ["render", "nowhere.glb", "--ray", "auto"])
    assert result.exit_code == 2 and "nowhere.glb: no such file" in result.stderr


# -- on the cluster --------------------------------------------------------------------------------------------


def test_cornell_in_8_tasks_equals_the_local_render(
    cluster: Any, merge_binary: Path, render_binary: Path, options: TaskOptions, tmp_path: Path
) -> None:
    done = _render("cornell", JOB, tmp_path / "merged.exr", options, stats=tmp_path / "merged.json")
    assert_same_image(tmp_path / "merged.exr", _local_render(render_binary, "cornell", JOB, tmp_path / "local.exr"))
    assert sorted(p.sample_range for p in done.parts) == distributed.sample_ranges(16, 8)
    assert len(done.nodes) >= 2  # three one-CPU nodes, eight tasks: Ray spread them
    merged = dacrt.read_exr(tmp_path / "merged.exr").attributes
    assert (merged["dacrt/sampleBegin"], merged["dacrt/sampleCount"], merged["dacrt/spp"]) == (0, 16, 16)
    statistics = json.loads((tmp_path / "merged.json").read_text())
    assert (statistics["job"]["sample_begin"], statistics["job"]["sample_count"]) == (0, 16)
    assert statistics["totals"]["primary_rays"] == 64 * 64 * 16


def test_bunny_through_the_command_equals_the_local_render(
    cluster: Any, merge_binary: Path, render_binary: Path, bunny: Path, tmp_path: Path
) -> None:
    job = {**JOB, "method": "afra"}
    out = tmp_path / "b.exr"
    result = CliRunner().invoke(app, [
        "render", str(bunny), "--ray", cluster.address, "--tasks", "8", "--environment", "1",
        "--render-exe", str(render_binary), "--out", str(out), "--stats", str(tmp_path / "b.json"),
        "--preview", str(tmp_path / "b.png"), *_job_args(job),
    ])  # fmt: skip
    assert result.exit_code == 0, result.stderr
    assert f"image: {out}" in result.stdout and "16 spp in 8 tasks" in result.stderr
    assert (tmp_path / "b.png").read_bytes()[:4] == b"\x89PNG"
    local = _local_render(render_binary, str(bunny), job, tmp_path / "local.exr", "--environment", "1,1,1")
    assert_same_image(out, local)


def test_ray_auto_in_a_new_process_writes_the_local_image(
    cluster: Any, merge_binary: Path, render_binary: Path, tmp_path: Path
) -> None:
    """The issue's command, as a user types it (no --render-exe: each node finds dacrt-render itself, here through
    $DACRT_RENDER_EXE); `auto` in a fresh process joins the cluster this machine runs."""
    import sys

    dacrt_command = Path(sys.executable).parent / "dacrt"
    job = {**JOB, "spp": 8}
    env = {**os.environ, "DACRT_RENDER_EXE": str(render_binary), "DACRT_MERGE_EXE": str(merge_binary),
           "DACRT_NO_PROGRESS": "1"}  # fmt: skip
    done = subprocess.run([str(dacrt_command), "render", "cornell", "--ray", "auto", "--tasks", "4",
                           *_job_args(job), "--out", str(tmp_path / "c.exr")], capture_output=True, text=True,
                          timeout=300, env=env)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "8 spp in 4 tasks" in done.stderr
    assert_same_image(tmp_path / "c.exr", _local_render(render_binary, "cornell", job, tmp_path / "local.exr"))


def test_a_killed_worker_node_loses_nothing(
    cluster: Any, merge_binary: Path, render_binary: Path, options: TaskOptions, tmp_path: Path
) -> None:
    """A third worker joins; when the first part arrives (the other seven tasks queued or running on all three
    nodes) it is killed. Ray runs its tasks again elsewhere: the image is still the local render's, and no part
    comes from the dead node but those it had finished before it died."""
    import time

    victim = cluster.add_node(**NODE)
    cluster.wait_for_nodes()
    killed_at: list[float] = []

    def on_part(part: distributed.PartTiming) -> None:
        if not killed_at:
            cluster.remove_node(victim, allow_graceful=False)
            killed_at.append(time.time())

    job = {**JOB, "spp": 32}  # 4 samples per task: each task runs long enough to be caught by the kill
    done = _render("cornell", job, tmp_path / "merged.exr", options, on_part=on_part)
    assert killed_at and len(done.parts) == 8
    assert all(p.process_ended_at < killed_at[0] for p in done.parts if p.node.node_id == victim.node_id)
    assert_same_image(tmp_path / "merged.exr", _local_render(render_binary, "cornell", job, tmp_path / "local.exr"))


def test_a_scene_that_fails_to_load_ends_the_job_with_the_loaders_message(
    cluster: Any, merge_binary: Path, render_binary: Path, options: TaskOptions, tmp_path: Path
) -> None:
    broken = tmp_path / "broken.glb"
    broken.write_bytes(b"glTF but not really a binary glTF file")
    local = subprocess.run([str(render_binary), str(broken), "--out", str(tmp_path / "x.exr")], capture_output=True,
                           text=True, timeout=60)  # fmt: skip
    assert local.returncode != 0
    loader_message = local.stderr.strip().splitlines()[-1].split("broken.glb: ", 1)[1]  # after the file's path
    with pytest.raises(distributed.DistributedError) as caught:
        _render(broken, JOB, tmp_path / "never.exr", options)
    message = str(caught.value)
    assert message.startswith("task ") and " on " in message and "node " in message, message
    assert loader_message in message and "broken.glb" in message
    assert not (tmp_path / "never.exr").exists()

    result = CliRunner().invoke(app, ["render", str(broken), "--ray", cluster.address, "--tasks", "2",
                                      "--render-exe", str(render_binary), "--out", str(tmp_path / "never.exr")])
    assert result.exit_code == 1 and loader_message in result.stderr


def test_tasks_larger_than_every_node_are_refused_at_once(cluster: Any, render_binary: Path, tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["render", "cornell", "--ray", cluster.address, "--cpus-per-task", "2",
                                      "--render-exe", str(render_binary), "--out", str(tmp_path / "never.exr")])
    assert result.exit_code == 1 and "--cpus-per-task 2: no node of the cluster has that many CPUs" in result.stderr
    assert not (tmp_path / "never.exr").exists()


def test_a_merge_of_mismatched_parts_is_refused(merge_binary: Path, render_binary: Path, tmp_path: Path) -> None:
    def part(name: str, begin: int, count: int, seed: int) -> tuple[Path, Path]:
        out, stats = tmp_path / f"{name}.exr", tmp_path / f"{name}.json"
        job = {**JOB, "width": 16, "height": 16, "spp": 4, "seed": seed}
        _local_render(render_binary, "cornell", job, out, "--sample-begin", str(begin), "--sample-count", str(count),
                      "--stats", str(stats))  # fmt: skip
        return out, stats

    a, a_stats = part("a", 0, 2, 7)
    b, _ = part("b", 2, 2, 8)  # another seed: another job
    c, _ = part("c", 1, 3, 7)  # overlaps a
    d, d_stats = part("d", 2, 2, 7)
    with pytest.raises(distributed.MergeError, match="seed"):
        distributed.merge_parts([a, b], tmp_path / "ab.exr")
    with pytest.raises(distributed.MergeError, match="refused"):
        distributed.merge_parts([a, c], tmp_path / "ac.exr")
    with pytest.raises(distributed.MergeError, match="refused"):
        distributed.merge_parts([a], tmp_path / "a-alone.exr")  # samples 2..3 missing
    distributed.merge_parts([d, a], tmp_path / "ad.exr", stats=[d_stats, a_stats], stats_out=tmp_path / "ad.json")
    assert_same_image(tmp_path / "ad.exr", _local_render(render_binary, "cornell",
                                                          {**JOB, "width": 16, "height": 16, "spp": 4},
                                                          tmp_path / "full.exr"))  # fmt: skip


def _keys(value: Any, prefix: str = "") -> set[str]:
    """Every key path of a JSON document (list items as [])."""
    if isinstance(value, dict):
        return {p for k, v in value.items() for p in {f"{prefix}.{k}"} | _keys(v, f"{prefix}.{k}")}
    if isinstance(value, list):
        return {p for item in value for p in _keys(item, f"{prefix}[]")}
    return set()


def test_compare_on_ray_reports_what_the_server_run_reports(
    cluster: Any, server: dacrt.LocalServer, render_binary: Path, tmp_path: Path
) -> None:
    (tmp_path / "quad").mkdir()
    write_quad_gltf(tmp_path / "quad")
    (tmp_path / "set.toml").write_text(SCENE_SET)
    common = ["compare", "--scenes", str(tmp_path / "set.toml"), "--methods", "afra,ours", "--min-speedup", "0.01",
              "--no-plots"]  # fmt: skip
    local = CliRunner().invoke(app, [*common, "--report", str(tmp_path / "local")], env={"DACRT_SERVER": server.url})
    assert local.exit_code == 0, local.stderr
    on_ray = CliRunner().invoke(app, [*common, "--report", str(tmp_path / "ray"), "--ray", cluster.address,
                                      "--render-exe", str(render_binary)])  # fmt: skip
    assert on_ray.exit_code == 0, on_ray.stderr
    a = json.loads((tmp_path / "local" / "report.json").read_text())
    b = json.loads((tmp_path / "ray" / "report.json").read_text())

    # The same fields, but for the service's own in each job's spec (clientToken, priority, defaults it fills in),
    # plus where the jobs ran.
    extra = _keys(b) - _keys(a)
    assert all(k.startswith(".ray") or ".node" in k for k in extra), sorted(extra)
    missing = {k for k in _keys(a) - _keys(b) if ".spec." not in k}
    assert not missing, sorted(missing)
    job_fields = ("width", "height", "spp", "bounces", "method", "seed")
    for sa, sb in zip(a["scenes"], b["scenes"], strict=True):
        ra, rb = sa["runs"]["ours"][0]["spec"], sb["runs"]["ours"][0]["spec"]
        assert {k: rb[k] for k in job_fields} == {k: ra[k] for k in job_fields}
    assert b["scenes"][0]["scene_id"] == "cornell" and b["scenes"][1]["scene_id"].startswith("sha256:")
    assert [s["name"] for s in b["scenes"]] == ["cornell", "quad"] and b["skipped"] == a["skipped"]
    assert b["passed"] and [g["status"] for g in b["gates"]] == [g["status"] for g in a["gates"]]
    # The same jobs give the same images, whichever node or thread count ran them.
    for sa, sb in zip(a["scenes"], b["scenes"], strict=True):
        for method in ("afra", "ours"):
            assert sb["summary"][method]["image_checksum"] == sa["summary"][method]["image_checksum"]
        for run in sb["runs"]["ours"]:
            assert run["node"]["node_id"] in {n["node_id"] for n in b["ray"]["nodes"]}
    markdown = (tmp_path / "ray" / "report.md").read_text()
    assert "| afra |" in markdown and "bit-identical: yes" in markdown and "Accuracy vs time" in markdown


# -- frame sequences: one task per frame -------------------------------------------------------------------------

FRAME_JOB = {"width": 32, "height": 16, "spp": 2, "bounces": 1, "seed": 5, "method": "ours"}


def test_frame_ranges_and_patterns_are_checked_before_ray_starts() -> None:
    from dacrt.distributed._frames import pattern_problem

    for frames, field in ((dacrt.FrameRange(start=-1, end=2), "frames.start"),
                          (dacrt.FrameRange(start=3, end=1), "frames.end"),
                          (dacrt.FrameRange(start=0, end=2, step=0), "frames.step"),
                          (dacrt.FrameRange(start=0, end=2, fps=0.0), "frames.fps")):  # fmt: skip
        with pytest.raises(ValueError, match=field):
            distributed.check_range(frames)
    several = dacrt.FrameRange(start=0, end=3)
    assert pattern_problem(several, {"--out": "f.exr", "--preview": None}) == (
        "--out", "'f.exr' has no #### for the frame number, so every frame would overwrite it")  # fmt: skip
    assert pattern_problem(several, {"--out": "f.##.exr", "--preview": "walk.gif"}) is None
    assert pattern_problem(dacrt.FrameRange(start=2, end=2), {"--out": "f.exr"}) is None
    # A job that leaves the environment unset is black, as on the service (dacrt-render's own default is auto).
    job = dacrt.RenderJob(scene_id="x")
    assert distributed.render_arguments(job, threads=1)[-2:] == ["--environment", "0"]


def test_frames_on_ray_are_one_task_each_and_equal_local_renders_of_each_frame(
    cluster: Any, render_binary: Path, tmp_path: Path
) -> None:
    scene = write_animated_gltf(tmp_path)
    result = CliRunner().invoke(app, [
        "render", str(scene), "--ray", cluster.address, "--render-exe", str(render_binary),
        "--frames", "0-4:2", "--fps", "2", "--out", str(tmp_path / "f.####.exr"),
        "--stats", str(tmp_path / "f.####.json"), "--preview", str(tmp_path / "slide.gif"), *_job_args(FRAME_JOB),
    ])  # fmt: skip
    assert result.exit_code == 0, result.stderr
    assert "3 frames as 3 tasks" in result.stderr
    # The same sequence by one local dacrt-render: every frame equal, the automatic camera included.
    _local_render(render_binary, str(scene), FRAME_JOB, tmp_path / "local.####.exr", "--frames", "0-4:2", "--fps", "2",
                  "--environment", "0")  # fmt: skip
    for frame in (0, 2, 4):
        exr = tmp_path / f"f.{frame:04d}.exr"
        attributes = dacrt.read_exr(exr).attributes
        assert attributes["dacrt/frame"] == frame
        assert attributes["dacrt/animationTime"] == pytest.approx(frame / 2)
        assert json.loads((tmp_path / f"f.{frame:04d}.json").read_text())["totals"]["primary_rays"] == 32 * 16 * 2
        assert_same_image(exr, tmp_path / f"local.{frame:04d}.exr")
    from PIL import Image

    with Image.open(tmp_path / "slide.gif") as gif:
        assert gif.n_frames == 3
        assert gif.info["duration"] == 1000  # 2 fps, every 2nd frame: one GIF frame a second
    assert not list(tmp_path.glob("f.*.png"))  # the previews went into the GIF


def test_a_frame_past_the_animation_ends_the_sequence_naming_it(
    cluster: Any, render_binary: Path, options: TaskOptions, tmp_path: Path
) -> None:
    scene = write_animated_gltf(tmp_path, seconds=1.0)
    job = dacrt.RenderJob.model_validate({"scene_id": str(scene), **FRAME_JOB})
    past = r"task \d/3 \(frame (28|29|30)\) on .*: --frames: frame (28|29|30) is at .* past the end of animation 0"
    with pytest.raises(distributed.DistributedError, match=past):
        distributed.render_frames(scene, job, dacrt.FrameRange(start=28, end=30), tmp_path / "f.##.exr",
                                  options=options)  # fmt: skip
