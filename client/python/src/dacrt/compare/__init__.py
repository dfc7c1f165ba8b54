"""`dacrt compare`: render a scene set with every method, write report.json, report.md and plots, check gates.

report.json holds the raw samples (every job's parameters, timings, counters and image checksum) and is
versioned (``format`` dacrt-compare, ``schema_version``); report.md and the plots are pure functions of it.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .._client import Client
from .gates import FAILED, GateSettings, evaluate_gates, passed
from .report import render_markdown, write_plots
from .runner import REPORT_FORMAT, REPORT_SCHEMA_VERSION, BaseRunner, run_scene_set
from .sceneset import SceneSet, SceneSetError, load_scene_set

__all__ = [
    "FAILED",
    "REPORT_FORMAT",
    "REPORT_SCHEMA_VERSION",
    "BaseRunner",
    "GateSettings",
    "SceneSet",
    "SceneSetError",
    "evaluate_gates",
    "load_baseline",
    "load_scene_set",
    "render_markdown",
    "run_compare",
    "write_report",
]


def load_baseline(path: str | Path) -> dict[str, Any]:
    try:
        document: dict[str, Any] = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ValueError(f"{path}: no such file") from None
    except ValueError as error:
        raise ValueError(f"{path}: not JSON ({error})") from None
    if document.get("format") != REPORT_FORMAT:
        raise ValueError(f"{path}: not a dacrt compare report.json")
    return document


def write_report(report: dict[str, Any], folder: Path, *, plots: bool = True) -> list[Path]:
    """report.json, report.md and the plots (PNG and SVG) in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    names = write_plots(report, folder) if plots else []
    (folder / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    (folder / "report.md").write_text(render_markdown(report, names))
    return [folder / "report.json", folder / "report.md"] + [folder / f"{n}.{s}" for n in names for s in ("png", "svg")]


def run_compare(
    client: Client | BaseRunner,
    scene_set: SceneSet,
    methods: Sequence[str],
    report_dir: Path,
    *,
    repeat: int = 1,
    gates: GateSettings | None = None,
    baseline: dict[str, Any] | None = None,
    metric: str = "trace_ms",
    plots: bool = True,
    log: Callable[[str], None] = lambda _: None,
) -> dict[str, Any]:
    report = run_scene_set(client, scene_set, methods, repeat=repeat, metric=metric, log=log)
    report["gates"] = evaluate_gates(report, gates or GateSettings(), baseline)
    report["passed"] = passed(report["gates"])
    write_report(report, report_dir, plots=plots)
    return report
