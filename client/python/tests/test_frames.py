"""Frame jobs (RenderJob.frames) from Python: the models, the client's per-frame downloads against the real
server, and ``dacrt render --frames`` writing each frame's files to #### paths as dacrt-render names them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import dacrt
from dacrt.cli._frames import frame_path

from .scenes import write_animated_gltf

SMALL = {"width": 16, "height": 16, "spp": 1, "bounces": 1}


def test_a_frame_range_parses_like_dacrt_render_and_goes_out_in_camel_case() -> None:
    frames = dacrt.FrameRange.parse("2-10:4", fps=12, animation="slide")
    assert frames.frames == [2, 6, 10]
    job = dacrt.RenderJob(scene_id="cornell", frames=frames)
    assert job.to_json_dict()["frames"] == {"start": 2, "end": 10, "step": 4, "fps": 12.0, "animation": "slide"}
    assert dacrt.FrameRange.parse("7").frames == [7]
    with pytest.raises(ValueError, match="A-B or A-B:STEP"):
        dacrt.FrameRange.parse("a-b")
    # The server's answer: progress over frames and the finished frames.
    answer = dacrt.Job.model_validate({"progress": {"framesDone": 2, "framesTotal": 5, "frame": 2},
                                       "finishedFrames": [{"frame": 0, "attempt": 1}, {"frame": 1, "attempt": 2}]})
    assert (answer.progress.frames_done, answer.progress.frames_total, answer.progress.frame) == (2, 5, 2)
    assert [f.attempt for f in answer.finished_frames] == [1, 2]


def test_frame_path_pads_the_first_run_of_hashes() -> None:
    assert frame_path("walk.####.exr", 12) == Path("walk.0012.exr")
    assert frame_path("out/f#.png", 123) == Path("out/f123.png")
    assert frame_path("still.exr", 3) == Path("still.exr")


def test_the_client_renders_frames_and_downloads_each(client: dacrt.Client, tmp_path: Path) -> None:
    scene = client.upload_scene(write_animated_gltf(tmp_path, seconds=2.0))
    job = client.submit(dacrt.RenderJob(scene_id=scene.id, frames=dacrt.FrameRange(start=0, end=4, fps=2), **SMALL))
    done = client.wait(job.id, progress=False)
    assert done.state is dacrt.JobState.SUCCEEDED
    assert [f.frame for f in client.frames(job.id)] == [0, 1, 2, 3, 4]
    assert done.progress.frames_done == done.progress.frames_total == 5
    for frame in (0, 4):
        image = client.frame_image(job.id, frame)
        assert image.attributes["dacrt/frame"] == frame
        assert image.attributes["dacrt/animationTime"] == pytest.approx(frame / 2)
        assert image.attributes["dacrt/animation"] == "0 'slide'"
        assert json.loads(client.frame_bytes(job.id, frame, "stats.json"))["job"]["width"] == 16
        assert client.frame_bytes(job.id, frame, "preview.png").startswith(b"\x89PNG")
    # The quad slides: the first and last frames differ.
    assert client.frame_image(job.id, 0).pixel_checksum() != client.frame_image(job.id, 4).pixel_checksum()
    saved = client.save_frame(job.id, 2, tmp_path / "f2.exr")
    assert dacrt.read_exr(saved).attributes["dacrt/frame"] == 2
    with pytest.raises(dacrt.NotFoundError) as missing:
        client.frame_bytes(job.id, 9)
    assert missing.value.field == "frame"


def test_a_bad_range_is_refused_naming_its_field(client: dacrt.Client, tmp_path: Path) -> None:
    scene = client.upload_scene(write_animated_gltf(tmp_path, seconds=2.0))
    with pytest.raises(dacrt.BadRequestError) as past_end:  # 2 s at 24 fps: frames 0-48
        client.submit(dacrt.RenderJob(scene_id=scene.id, frames=dacrt.FrameRange(start=0, end=49), **SMALL))
    assert past_end.value.field == "frames.end"
    assert "past the end of animation 0 'slide'" in past_end.value.message
    with pytest.raises(dacrt.BadRequestError) as unknown:
        client.submit(dacrt.RenderJob(scene_id=scene.id, frames=dacrt.FrameRange(end=1, animation="walk"), **SMALL))
    assert unknown.value.field == "frames.animation"


CLI_SMALL = ["--width", "16", "--height", "16", "--spp", "1", "--bounces", "1"]


def test_dacrt_render_frames_writes_each_frame_to_its_pattern(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    scene = write_animated_gltf(tmp_path, seconds=2.0)
    out = tmp_path / "out"
    code, stdout, stderr = run("render", str(scene), *CLI_SMALL, "--frames", "0-4:2", "--fps", "2",
                               "--out", str(out / "walk.####.exr"), "--stats", str(out / "walk.####.json"),
                               "--preview", str(out / "walk.gif"))  # fmt: skip
    assert code == 0, stderr
    for frame in (0, 2, 4):
        assert dacrt.read_exr(out / f"walk.{frame:04d}.exr").attributes["dacrt/frame"] == frame
        assert json.loads((out / f"walk.{frame:04d}.json").read_text())["job"]["height"] == 16
    assert not (out / "walk.0001.exr").exists()
    assert (out / "walk.gif").read_bytes().startswith(b"GIF8")
    assert "3 frames" in stderr and "walk.0004.exr" in stdout


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["--frames", "0-2", "--out", "still.exr"], "--out"),
        (["--frames", "0-2", "--preview", "still.png"], "--preview"),
        (["--fps", "12"], "--fps"),
        (["--animation", "walk"], "--animation"),
        (["--frames", "x-y"], "--frames"),
    ],
)
def test_dacrt_render_frames_usage_errors_name_the_option(run, args: list[str], named: str) -> None:  # type: ignore[no-untyped-def]
    code, _, stderr = run("render", "cornell", *CLI_SMALL, *args)
    assert code == 2
    assert named in stderr
