"""The gates of `dacrt compare`: pure functions of a report (and a baseline report), each passed, failed,
inconclusive (a time gate whose repeats disagree) or skipped (nothing to compare)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .runner import COUNTERS

PASSED, FAILED, INCONCLUSIVE, SKIPPED = "passed", "failed", "inconclusive", "skipped"


@dataclass(frozen=True)
class GateSettings:
    #: afra and ours must render bit-identical images (the same seed gives the same image)
    identical: bool = True
    #: a deterministic counter may move this much (relative) against --baseline
    counter_tolerance: float = 0.001
    #: ours must be at least this fast against afra (afra time / ours time); 0 turns the gate off
    min_speedup: float = 0.5


def _gate(name: str, status: str, detail: str, scene: str = "") -> dict[str, str]:
    return {"name": name, "scene": scene, "status": status, "detail": detail}


def identical_gates(report: dict[str, Any]) -> list[dict[str, str]]:
    gates = []
    for scene in report["scenes"]:
        identical = scene["agreement"].get("afra_ours_identical")
        if identical is None:
            continue
        summary = scene["summary"]
        detail = ("afra and ours images are bit-identical" if identical else
                  f"afra {summary['afra']['image_checksum'][:19]}… ≠ ours {summary['ours']['image_checksum'][:19]}…")
        gates.append(_gate("identical", PASSED if identical else FAILED, detail, scene["name"]))
    return gates


def speedup_gates(report: dict[str, Any], minimum: float) -> list[dict[str, str]]:
    """ours/afra speed-up below ``minimum`` fails only when every repeat says so (else: inconclusive)."""
    gates = []
    for scene in report["scenes"]:
        against = scene["speedups"].get("afra")
        if against is None:
            continue
        median, pairs = against["speedup"], against["per_repeat"]
        text = f"ours vs afra speed-up {median:.3f} (median of {len(pairs)}), threshold {minimum:g}"
        if median >= minimum:
            status = PASSED
        elif all(p < minimum for p in pairs):
            status = FAILED
        else:
            status = INCONCLUSIVE
            text += "; the repeats disagree: " + ", ".join(f"{p:.3f}" for p in pairs)
        gates.append(_gate("speedup", status, text, scene["name"]))
    return gates


def counter_gates(report: dict[str, Any], baseline: dict[str, Any], tolerance: float) -> list[dict[str, str]]:
    """Every deterministic counter of every scene and method that both reports rendered with the same spec."""
    gates = []
    old_scenes = {s["name"]: s for s in baseline.get("scenes", [])}
    for scene in report["scenes"]:
        old = old_scenes.get(scene["name"])
        if old is None:
            gates.append(_gate("counters", SKIPPED, "not in the baseline", scene["name"]))
            continue
        for method, summary in scene["summary"].items():
            old_summary = old["summary"].get(method)
            if old_summary is None:
                continue
            new_spec = {k: v for k, v in scene["runs"][method][0]["spec"].items() if k != "sceneId"}
            old_spec = {k: v for k, v in old["runs"][method][0]["spec"].items() if k != "sceneId"}
            if new_spec != old_spec:
                gates.append(_gate("counters", SKIPPED, f"{method}: the job differs from the baseline's",
                                   scene["name"]))  # fmt: skip
                continue
            moved = []
            for counter in COUNTERS:
                before, now = old_summary["counters"][counter], summary["counters"][counter]
                change = (now - before) / before if before else (0.0 if now == before else float("inf"))
                if abs(change) > tolerance:
                    moved.append(f"{counter} {before} → {now} ({change:+.2%})")
            status = FAILED if moved else PASSED
            detail = f"{method}: " + ("; ".join(moved) if moved else f"within {tolerance:.2%} of the baseline")
            gates.append(_gate("counters", status, detail, scene["name"]))
    return gates


def evaluate_gates(
    report: dict[str, Any], settings: GateSettings, baseline: dict[str, Any] | None = None
) -> list[dict[str, str]]:
    gates: list[dict[str, str]] = []
    if settings.identical:
        gates += identical_gates(report)
    if settings.min_speedup > 0:
        gates += speedup_gates(report, settings.min_speedup)
    if baseline is not None:
        gates += counter_gates(report, baseline, settings.counter_tolerance)
    else:
        gates.append(_gate("counters", SKIPPED, "no --baseline given"))
    return gates


def passed(gates: list[dict[str, str]]) -> bool:
    return not any(g["status"] == FAILED for g in gates)
