"""Merging sample-range parts into the job's image and statistics with dacrt-merge (on the driver)."""

from __future__ import annotations

import os
import subprocess
from collections.abc import Sequence
from pathlib import Path

from .._server import find_program
from ._cluster import DistributedError

MERGE_PROGRAM = "dacrt-merge"
MERGE_PROGRAM_ENV = "DACRT_MERGE_EXE"


class MergeError(DistributedError):
    """dacrt-merge refused the parts (of different jobs, overlapping or missing ranges) or failed; the message
    is its own, naming the field or the ranges."""


def find_merge_program(explicit: str | os.PathLike[str] | None = None) -> Path:
    """``explicit``, else $DACRT_MERGE_EXE, else build/cli/dacrt-merge above the working folder or this
    package, else dacrt-merge on PATH."""
    found = find_program(MERGE_PROGRAM, "cli", MERGE_PROGRAM_ENV, explicit)
    if found is None:
        where = f"{explicit} is not an executable file" if explicit else (
            f"no {MERGE_PROGRAM}: build it (scripts/build.sh), set {MERGE_PROGRAM_ENV} or put it on PATH")  # fmt: skip
        raise DistributedError(where)
    return found


def merge_parts(
    parts: Sequence[Path],
    out: Path,
    *,
    stats: Sequence[Path] = (),
    stats_out: Path | None = None,
    preview: Path | None = None,
    program: str | os.PathLike[str] | None = None,
) -> None:
    """Merges part EXRs (and their statistics) into ``out`` (``stats_out``, ``preview``) with dacrt-merge; raises
    MergeError with its message when it refuses them."""
    command = [str(find_merge_program(program)), *map(str, parts), "--out", str(out)]
    if stats:
        command += ["--stats", *map(str, stats)]
        if stats_out is not None:
            command += ["--stats-out", str(stats_out)]
    if preview is not None:
        command += ["--preview", str(preview)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        lines = [line.strip() for line in done.stderr.splitlines() if line.strip().startswith(f"{MERGE_PROGRAM}:")]
        message = lines[0].removeprefix(f"{MERGE_PROGRAM}:").strip() if lines else done.stderr.strip()
        raise MergeError(f"{MERGE_PROGRAM} refused the parts: {message}" if done.returncode == 2
                         else f"{MERGE_PROGRAM} failed (status {done.returncode}): {message}")  # fmt: skip
