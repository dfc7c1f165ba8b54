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

from ._cluster import ClusterInfo, DistributedError, cluster_info, import_ray, require_cpus
from ._render import PartTiming, Submitted, TaskOptions, gather, submit
from ._scene import ScenePackage, package_scene
from ._tasks import TaskResult, render_arguments
from ..models import RenderJob

_HASHES = re.compile(r"#+")


@dataclass(frozen=True)
class FrameRange:
    """Frames ``start`` to ``end`` (inclusive, every ``step``-th) of an animation, frame n at n / ``fps`` seconds
    (dacrt-render's --frames, --fps and --animation)."""

    start: int
    end: int
    step: int = 1
    fps: float = 24.0
    animation: str | None = None

    def __post_init__(self) -> None:
        if self.start < 0:
            raise ValueError(f"--frames: frame {self.start} is negative")
        if self.end < self.start:
            raise ValueError(f"--frames: {self.start}-{self.end} is inverted (the first frame, {self.start}, is after "
                             f"the last, {self.end})")  # fmt: skip
        if self.step < 1:
            raise ValueError(f"--frames: the step must be at least 1, got {self.step}")
        if not self.fps > 0 or self.fps == float("inf"):
            raise ValueError(f"--fps: must be positive and finite, got {self.fps}")

    @classmethod
    def parse(cls, text: str, fps: float = 24.0, animation: str | None = None) -> FrameRange:
        """``A-B`` or ``A-B:STEP``, as dacrt-render reads --frames."""
        match = re.fullmatch(r"(-?\d+)-(-?\d+)(?::(-?\d+))?", text.strip())
        if match is None:
            raise ValueError(f"--frames: expected A-B or A-B:STEP (frame numbers from 0), got '{text}'")
        step = int(match.group(3)) if match.group(3) is not None else 1
        return cls(int(match.group(1)), int(match.group(2)), step, fps, animation)

    @property
    def numbers(self) -> list[int]:
        return list(range(self.start, self.end + 1, self.step))

    def arguments(self, frame: int) -> list[str]:
        """dacrt-render's options for one frame of the range."""
        args = ["--frames", f"{frame}-{frame}", "--fps", repr(self.fps)]
        return args + (["--animation", self.animation] if self.animation else [])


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


def _check_patterns(frames: FrameRange, outputs: dict[str, Path | None]) -> None:
    if len(frames.numbers) < 2:
        return
    for option, path in outputs.items():
        if path is None or "#" in os.fspath(path) or (option == "--preview" and is_sequence_gif(path)):
            continue
        raise DistributedError(f"{option}: '{path}' has no #### for the frame number, so every frame would "
                               "overwrite it")  # fmt: skip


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
    _check_patterns(frames, {"--out": out, "--stats": stats, "--preview": preview})
    cluster = cluster_info()
    require_cpus(options.cpus)
    package: ScenePackage = package_scene(scene)
    arguments = render_arguments(job, threads=max(1, int(options.cpus)))
    scene_ref = ray.put(package)
    submitted: dict[int, Submitted] = {}
    for index, frame in enumerate(frames.numbers):
        label = f"{index + 1}/{len(frames.numbers)} (frame {frame})"
        submitted[frame] = submit(scene_ref, arguments + frames.arguments(frame), None, label, options,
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
        write_gif(gif, [previews[f] for f in frames.numbers], frames.fps / frames.step)
    return DistributedFrames(
        scene=package.name, frames=frames.numbers, cluster=cluster, parts=parts, files=files, gif=gif,
        wall_seconds=time.monotonic() - started, arguments=arguments,
    )  # fmt: skip
