"""A frame sequence of an animated glTF spread over a Ray cluster, one task per frame.

Frames are the natural unit of an animation on a farm: each is a whole render of its own (``dacrt-render
--frames N-N``), so nothing needs merging, a lost node costs one frame (Ray runs that task again), and the driver
writes each frame's EXR, statistics and preview as it arrives, named by the outputs' ``####``. A ``.gif``
preview without ``####`` is one animated GIF of the sequence, made from the frames' previews at the end."""

from __future__ import annotations

import io
import os
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..models import FrameRange, RenderJob
from ._cluster import ClusterInfo, DistributedError, cluster_info, import_ray, require_cpus
from ._render import PartTiming, Submitted, TaskOptions, gather, submit
from ._scene import ScenePackage, package_scene
from ._tasks import TaskResult, render_arguments

_HASHES = re.compile(r"#+")
#: dacrt-render's --fps default (and the service's), for the GIF's rate when the range leaves fps unset.
DEFAULT_FPS = 24.0


def check_range(frames: FrameRange) -> None:
    """The checks the service makes on submission (no server sees a Ray sequence): ValueError naming the field.
    A range past the animation's end is dacrt-render's to refuse, in the first task."""
    step = frames.step if frames.step is not None else 1
    if frames.start < 0:
        raise ValueError(f"frames.start: frame {frames.start} is negative")
    if frames.end < frames.start:
        raise ValueError(f"frames.end: {frames.start}-{frames.end} is inverted (the first frame, {frames.start}, "
                         f"is after the last, {frames.end})")  # fmt: skip
    if step < 1:
        raise ValueError(f"frames.step: must be at least 1, got {step}")
    if frames.fps is not None and not 0 < frames.fps <= 1000:
        raise ValueError(f"frames.fps: must be in (0, 1000] frames per second, got {frames.fps}")


def frame_arguments(frames: FrameRange, frame: int) -> list[str]:
    """dacrt-render's options for one frame of the range (its fps and animation, else dacrt-render's defaults,
    which are the service's). An automatic camera frames the range's first frame in every task, as one
    dacrt-render of the whole range would, so that the frames line up."""
    args = ["--frames", f"{frame}-{frame}", "--framing-frame", str(frames.start)]
    if frames.fps is not None:
        args += ["--fps", repr(frames.fps)]
    return args + (["--animation", frames.animation] if frames.animation else [])


def frame_path(pattern: str | os.PathLike[str], frame: int) -> Path:
    """``pattern`` with its first run of ``#`` replaced by ``frame``, zero-padded to the run's length
    (``walk.####.exr`` -> ``walk.0012.exr``), as dacrt-render names its outputs; unchanged without one."""
    text = os.fspath(pattern)
    return Path(_HASHES.sub(lambda run: str(frame).zfill(len(run.group())), text, count=1))


def is_sequence_gif(path: str | os.PathLike[str] | None) -> bool:
    return path is not None and os.fspath(path).lower().endswith(".gif") and "#" not in os.fspath(path)


def write_gif(path: Path, previews: list[bytes], fps: float) -> None:
    """An animated GIF, looping for ever, of PNG previews (each already tone-mapped by dacrt-render)."""
    from PIL import Image

    frames = [Image.open(io.BytesIO(png)).convert("RGB") for png in previews]
    # GIF counts each frame's delay in hundredths of a second.
    delay_ms = max(10, round(100 / fps) * 10)
    partial = path.with_name(path.name + ".partial")
    frames[0].save(partial, format="GIF", save_all=True, append_images=frames[1:], duration=delay_ms, loop=0)
    partial.replace(path)


@dataclass
class DistributedFrames:
    """What a distributed sequence did: each frame's files and task timing, and the GIF when one was asked for."""

    scene: str
    frames: list[int]
    cluster: ClusterInfo
    parts: dict[int, PartTiming]
    files: dict[int, dict[str, Path]]
    gif: Path | None
    wall_seconds: float
    arguments: list[str] = field(default_factory=list)


def pattern_problem(frames: FrameRange, outputs: dict[str, str | os.PathLike[str] | None]) -> tuple[str, str] | None:
    """(option, message) for the first per-frame output of a sequence of more than one frame whose path does not
    name the frame with ``#`` (every frame would overwrite it; a ``--preview`` ending in .gif without one is the
    sequence's animated preview instead); None when all are fine."""
    if len(frames.frames) < 2:
        return None
    for option, path in outputs.items():
        if path is None or "#" in os.fspath(path) or (option == "--preview" and is_sequence_gif(path)):
            continue
        return option, f"'{path}' has no #### for the frame number, so every frame would overwrite it"
    return None


def render_frames(
    scene: str | os.PathLike[str],
    job: RenderJob,
    frames: FrameRange,
    out: Path,
    *,
    stats: Path | None = None,
    preview: Path | None = None,
    options: TaskOptions | None = None,
    on_frame: Callable[[int, PartTiming], None] | None = None,
) -> DistributedFrames:
    """Renders ``frames`` of ``scene``'s animation with ``job``'s settings, one Ray task per frame, on the cluster
    this process is connected to, and writes each frame's ``out`` / ``stats`` / ``preview`` pattern as it
    arrives (``on_frame`` is then called). The first failing frame cancels the others and raises a
    DistributedError naming it (a range past the animation's end is one: dacrt-render checks it)."""
    options = options or TaskOptions()
    ray = import_ray()
    started = time.monotonic()
    try:
        check_range(frames)
    except ValueError as error:
        raise DistributedError(str(error)) from None
    problem = pattern_problem(frames, {"--out": out, "--stats": stats, "--preview": preview})
    if problem is not None:
        raise DistributedError(f"{problem[0]}: {problem[1]}")
    cluster = cluster_info()
    require_cpus(options.cpus)
    package: ScenePackage = package_scene(scene)
    arguments = render_arguments(job, threads=max(1, int(options.cpus)))
    scene_ref = ray.put(package)
    submitted: dict[int, Submitted] = {}
    for index, frame in enumerate(frames.frames):
        label = f"{index + 1}/{len(frames.frames)} (frame {frame})"
        submitted[frame] = submit(scene_ref, arguments + frame_arguments(frames, frame), None, label, options,
                                  preview=preview is not None)  # fmt: skip
    frame_of = {id(task): frame for frame, task in submitted.items()}
    parts: dict[int, PartTiming] = {}
    files: dict[int, dict[str, Path]] = {}
    previews: dict[int, bytes] = {}
    gif = preview if is_sequence_gif(preview) else None

    def arrived(task: Submitted, result: TaskResult, received_at: float) -> None:
        frame = frame_of[id(task)]
        written: dict[str, Path] = {}
        for kind, pattern, data in (("image", out, result.exr), ("stats", stats, result.stats),
                                    ("preview", None if gif else preview, result.preview)):  # fmt: skip
            if pattern is None or data is None:
                continue
            target = frame_path(pattern, frame)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
            written[kind] = target
        if gif is not None and result.preview is not None:
            previews[frame] = result.preview
        files[frame] = written
        parts[frame] = PartTiming.of(task, result, received_at)
        if on_frame is not None:
            on_frame(frame, parts[frame])

    gather(list(submitted.values()), options.max_retries, arrived)
    if gif is not None:
        gif.parent.mkdir(parents=True, exist_ok=True)
        fps = frames.fps if frames.fps is not None else DEFAULT_FPS
        write_gif(gif, [previews[f] for f in frames.frames], fps / (frames.step or 1))
    return DistributedFrames(
        scene=package.name, frames=frames.frames, cluster=cluster, parts=parts, files=files, gif=gif,
        wall_seconds=time.monotonic() - started, arguments=arguments,
    )  # fmt: skip
