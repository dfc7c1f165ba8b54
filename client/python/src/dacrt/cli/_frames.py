"""``dacrt render --frames``: the range's options checked and each finished frame's files downloaded to paths named
as dacrt-render names them (the first run of ``#`` in a path becomes the zero-padded frame number; the naming is
dacrt.distributed's, which needs no Ray to import)."""

from __future__ import annotations

from pathlib import Path

import typer

from .._client import Client, FrameFile
from ..distributed._frames import frame_path, is_sequence_gif, pattern_problem
from ..models import FrameRange, Job

__all__ = ["check_patterns", "download_frames", "frame_path", "frame_range"]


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
    problem = pattern_problem(frames, dict(paths))
    if problem is not None:
        raise typer.BadParameter(problem[1], param_hint=problem[0])


def download_frames(
    client: Client, job: Job, out: Path, stats: Path | None, preview: Path | None
) -> dict[str, list[str] | str]:
    """Writes each finished frame's files (and the sequence's GIF for a ``.gif`` preview without ``#``);
    answers what was written, by kind."""
    written: dict[str, list[str] | str] = {}
    per_frame: list[tuple[str, Path, FrameFile]] = [("image", out, "image.exr")]
    if stats is not None:
        per_frame.append(("stats", stats, "stats.json"))
    gif = is_sequence_gif(preview)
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
