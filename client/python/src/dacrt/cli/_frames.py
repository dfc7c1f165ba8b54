"""``dacrt render --frames``: the range's options checked and each finished frame's files downloaded to paths named
as dacrt-render names them (the first run of ``#`` in a path becomes the zero-padded frame number)."""

from __future__ import annotations

import re
from pathlib import Path

import typer

from .._client import Client, FrameFile
from ..models import FrameRange, Job

_HASHES = re.compile(r"#+")


def frame_path(pattern: str | Path, frame: int) -> Path:
    """``pattern`` with its first run of ``#`` replaced by ``frame``, zero-padded to the run's length
    (``walk.####.exr`` -> ``walk.0012.exr``); unchanged when it has none (as dacrt-render's frame_path)."""
    text = str(pattern)
    return Path(_HASHES.sub(lambda m: str(frame).zfill(len(m.group(0))), text, count=1))


def frame_range(frames: str | None, fps: float | None, animation: str | None) -> FrameRange | None:
    """--frames A-B[:STEP] with --fps and --animation (which need it); None without --frames."""
    if frames is None:
        for option, value in (("--fps", fps), ("--animation", animation)):
            if value is not None:
                raise typer.BadParameter("needs --frames", param_hint=option)
        return None
    try:
        return FrameRange.parse(frames, fps=fps, animation=animation)
    except ValueError as error:
        raise typer.BadParameter(str(error), param_hint="--frames") from None


def check_patterns(frames: FrameRange, paths: dict[str, Path | None]) -> None:
    """More than one frame: every per-frame output path must name the frame with ``#``, else every frame would
    overwrite it; a ``--preview`` ending in .gif without one is the sequence's animated preview instead."""
    if len(frames.frames) <= 1:
        return
    for option, path in paths.items():
        if path is None or "#" in str(path):
            continue
        if option == "--preview" and path.suffix.lower() == ".gif":
            continue
        raise typer.BadParameter(
            f"'{path}' has no #### for the frame number, so every frame would overwrite it", param_hint=option
        )


def download_frames(
    client: Client, job: Job, out: Path, stats: Path | None, preview: Path | None
) -> dict[str, list[str] | str]:
    """Writes each finished frame's files (and the sequence's GIF for a ``.gif`` preview without ``#``);
    answers what was written, by kind."""
    written: dict[str, list[str] | str] = {}
    per_frame: list[tuple[str, Path, FrameFile]] = [("image", out, "image.exr")]
    if stats is not None:
        per_frame.append(("stats", stats, "stats.json"))
    gif = preview is not None and "#" not in str(preview) and preview.suffix.lower() == ".gif"
    if preview is not None and not gif:
        per_frame.append(("preview", preview, "preview.png"))
    for kind, pattern, file in per_frame:
        written[kind] = [
            str(client.save_frame(job.id, f.frame, frame_path(pattern, f.frame), file)) for f in job.finished_frames
        ]
    if gif and preview is not None:
        preview.parent.mkdir(parents=True, exist_ok=True)
        preview.write_bytes(client.preview(job.id))
        written["preview"] = str(preview)
    return written
