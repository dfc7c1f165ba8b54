"""Rendering a scene set with every method, `repeat` times, into one versioned report (a plain dict, JSON)."""

from __future__ import annotations

import datetime as _dt
import os
import platform
import socket
import statistics
import subprocess
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .._client import Client
from .._images import Image, relative_mse, rmse
from ..models import JobState
from .sceneset import SceneEntry, SceneSet

REPORT_FORMAT = "dacrt-compare"
REPORT_SCHEMA_VERSION = 1
#: The counters that depend only on the job (not on the machine or its load): gated against a baseline.
COUNTERS = ("rays", "ray_box_tests", "ray_triangle_tests")


def machine_info() -> dict[str, Any]:
    cpu = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "hostname": socket.gethostname(),
        "platform": platform.platform(),
        "python": platform.python_version(),
        "cpus": os.cpu_count(),
        "cpu": cpu,
    }


def git_commit(folder: Path) -> str:
    try:
        out = subprocess.run(["git", "-C", str(folder), "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=10, check=True)  # fmt: skip
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def _median(values: Sequence[float]) -> float:
    return float(statistics.median(values)) if values else 0.0


class BaseRunner:
    """Where a scene set's jobs run: ``scene_id`` and ``render`` (a job's record for the report, and its image);
    ``run_entry`` and ``accuracy`` make an entry's part of the report from them. Runner: the render service;
    dacrt.distributed.RayRunner: Ray tasks."""

    def __init__(self, log: Callable[[str], None] = lambda _: None) -> None:
        self.log = log

    def scene_id(self, entry: SceneEntry) -> str:
        raise NotImplementedError

    def render(self, entry: SceneEntry, method: str, spp: int | None = None) -> tuple[dict[str, Any], Image]:
        raise NotImplementedError

    def describe(self) -> dict[str, Any]:
        """What the report adds about where the jobs ran (nothing for the service)."""
        return {}

    def start(self, entries: Sequence[SceneEntry], methods: Sequence[str], repeat: int) -> None:
        """Called once before the entries run: a runner that can run jobs at once starts them here (the
        service's queue is fed one job at a time)."""

    @staticmethod
    def planned_renders(entry: SceneEntry, methods: Sequence[str], repeat: int) -> list[tuple[str, int | None]]:
        """(method, spp) of every render run_entry and accuracy ask for, in their order (spp None: the entry's)."""
        renders: list[tuple[str, int | None]] = [(m, None) for _ in range(repeat) for m in methods]
        if entry.reference_spp:
            renders.append(("afra" if "afra" in methods else methods[0], entry.reference_spp))
            renders += [(m, spp) for m in methods for spp in entry.accuracy_spp]
        return renders

    def run_entry(self, entry: SceneEntry, methods: Sequence[str], repeat: int, metric: str) -> dict[str, Any]:
        runs: dict[str, list[dict[str, Any]]] = {m: [] for m in methods}
        images: dict[str, Image] = {}
        for index in range(repeat):  # interleaved, so that a machine's drift touches every method alike
            for method in methods:
                self.log(f"{entry.name}: {method} (run {index + 1}/{repeat})")
                record, image = self.render(entry, method)
                record["repeat"] = index
                runs[method].append(record)
                images.setdefault(method, image)
        summary = {}
        for method, records in runs.items():
            times = [r["timings"][metric] for r in records]
            summary[method] = {
                "median_ms": _median(times),
                "min_ms": min(times),
                "max_ms": max(times),
                "median_render_ms": _median([r["timings"]["render_ms"] for r in records]),
                "counters": records[0]["counters"],
                "counters_stable": all(r["counters"] == records[0]["counters"] for r in records),
                "rays_per_second": _median([r["rays_per_second"] for r in records]),
                "image_checksum": records[0]["image_checksum"],
                "images_stable": all(r["image_checksum"] == records[0]["image_checksum"] for r in records),
            }
        result: dict[str, Any] = {
            "name": entry.name,
            "scene": entry.scene if not entry.is_file else Path(entry.scene).name,
            "scene_id": self.scene_id(entry),
            "settings": entry.describe(),
            "runs": runs,
            "summary": summary,
            "speedups": _speedups(runs, metric),
            "agreement": _agreement(summary, images),
        }
        if entry.reference_spp:
            result["accuracy"] = self.accuracy(entry, methods, metric)
        return result

    def accuracy(self, entry: SceneEntry, methods: Sequence[str], metric: str) -> dict[str, Any]:
        """A reference at reference_spp (afra where it is compared, it being exact), then every method at each
        spp of accuracy_spp: RMSE and relMSE of RGB against the reference, with the render's time."""
        assert entry.reference_spp is not None
        reference_method = "afra" if "afra" in methods else methods[0]
        self.log(f"{entry.name}: reference at {entry.reference_spp} spp ({reference_method})")
        ref_record, ref_image = self.render(entry, reference_method, entry.reference_spp)
        reference = ref_image.rgb()
        series: dict[str, list[dict[str, Any]]] = {}
        for method in methods:
            points = []
            for spp in entry.accuracy_spp:
                self.log(f"{entry.name}: {method} at {spp} spp")
                record, image = self.render(entry, method, spp)
                rgb = image.rgb()
                points.append({
                    "spp": spp,
                    "job_id": record["job_id"],
                    "time_ms": record["timings"][metric],
                    "render_ms": record["timings"]["render_ms"],
                    "rmse": rmse(rgb, reference),
                    "rel_mse": relative_mse(rgb, reference),
                })  # fmt: skip
            series[method] = points
        return {"reference_spp": entry.reference_spp, "reference_method": reference_method,
                "reference_job_id": ref_record["job_id"], "series": series}  # fmt: skip


class Runner(BaseRunner):
    """The scene set's jobs on a render service, through its Client."""

    def __init__(self, client: Client, log: Callable[[str], None] = lambda _: None) -> None:
        super().__init__(log)
        self.client = client
        self._scene_ids: dict[str, str] = {}

    def scene_id(self, entry: SceneEntry) -> str:
        if entry.scene not in self._scene_ids:
            if entry.is_file:
                uploaded = self.client.upload_scene(entry.scene)
                self._scene_ids[entry.scene] = uploaded.id
            else:
                self._scene_ids[entry.scene] = self.client.scene(entry.scene).id
        return self._scene_ids[entry.scene]

    def render(self, entry: SceneEntry, method: str, spp: int | None = None) -> tuple[dict[str, Any], Image]:
        """One job to its end: its record for the report, and its image."""
        job = self.client.submit(entry.job(self.scene_id(entry), method, spp))
        job = self.client.wait(job.id, progress=False)
        if job.state is not JobState.SUCCEEDED:  # wait() raises for these; kept for clarity
            raise RuntimeError(f"job {job.id} ended {job.state.short}")
        report = self.client.statistics(job.id)
        image = self.client.image(job.id)
        timings = job.timings.model_dump() if job.timings else {}
        summary = job.statistics
        record: dict[str, Any] = {
            "job_id": job.id,
            "method": method,
            "spec": job.spec.to_json_dict() if job.spec else {},
            "timings": timings,
            "counters": {name: int(getattr(report.totals, name)) for name in COUNTERS},
            "rays_per_second": summary.rays_per_second if summary else 0.0,
            "image_checksum": image.pixel_checksum(),
        }
        return record, image


def _speedups(runs: dict[str, list[dict[str, Any]]], metric: str) -> dict[str, Any]:
    """ours against each other method: other time / ours time (above 1: ours is faster), per repeat and median."""
    out: dict[str, Any] = {}
    if "ours" not in runs:
        return out
    for other in runs:
        if other == "ours":
            continue
        pairs = [b["timings"][metric] / a["timings"][metric] if a["timings"][metric] > 0 else 0.0
                 for a, b in zip(runs["ours"], runs[other], strict=True)]  # fmt: skip
        ours_median = _median([r["timings"][metric] for r in runs["ours"]])
        other_median = _median([r["timings"][metric] for r in runs[other]])
        out[other] = {
            "speedup": other_median / ours_median if ours_median > 0 else 0.0,
            "time_ratio": ours_median / other_median if other_median > 0 else 0.0,
            "per_repeat": pairs,
        }
    return out


def _agreement(summary: dict[str, Any], images: dict[str, Image]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if "afra" in summary and "ours" in summary:
        out["afra_ours_identical"] = (
            summary["afra"]["image_checksum"] == summary["ours"]["image_checksum"]
            and summary["afra"]["images_stable"] and summary["ours"]["images_stable"]
        )
    if "embree" in images:
        base = "afra" if "afra" in images else next((m for m in images if m != "embree"), None)
        if base is not None:
            out["embree_rmse"] = rmse(images["embree"].rgb(), images[base].rgb())
            out["embree_rmse_against"] = base
    return out


def run_scene_set(
    client: Client | BaseRunner,
    scene_set: SceneSet,
    methods: Sequence[str],
    *,
    repeat: int = 1,
    metric: str = "trace_ms",
    log: Callable[[str], None] = lambda _: None,
) -> dict[str, Any]:
    """Renders every entry with every method and answers the report (gates are added by evaluate_gates)."""
    runner = client if isinstance(client, BaseRunner) else Runner(client, log)
    scenes: list[dict[str, Any]] = []
    skipped: list[dict[str, str]] = []
    present: list[SceneEntry] = []
    for entry in scene_set.entries:
        if entry.is_file and not Path(entry.scene).is_file():
            if entry.optional:
                skipped.append({"name": entry.name, "reason": f"{entry.scene} is absent"})
                log(f"{entry.name}: skipped ({entry.scene} is absent)")
                continue
            raise FileNotFoundError(f"scene {entry.name}: {entry.scene}: no such file")
        present.append(entry)
    runner.start(present, methods, repeat)
    for entry in present:
        scenes.append(runner.run_entry(entry, methods, repeat, metric))
    return {
        "format": REPORT_FORMAT,
        "schema_version": REPORT_SCHEMA_VERSION,
        "created_at": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "machine": machine_info(),
        "commit": git_commit(scene_set.path.resolve().parent),
        "scene_set": str(scene_set.path),
        "methods": list(methods),
        "repeat": repeat,
        "time_metric": metric,
        "scenes": scenes,
        "skipped": skipped,
        **runner.describe(),
    }
