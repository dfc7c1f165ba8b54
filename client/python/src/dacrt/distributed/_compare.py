"""`dacrt compare --ray`: every job of the scene set is one Ray task, all submitted at once and run wherever Ray
places them; each job runs whole on one node (its times are that node's, so the ratios between methods stay
those of one machine), and its record says which node."""

from __future__ import annotations

import json
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import asdict
from typing import Any

from .._images import Image, read_exr
from ..compare.runner import COUNTERS, BaseRunner
from ..compare.sceneset import SceneEntry
from ._cluster import cluster_info, import_ray, require_cpus
from ._render import Submitted, TaskOptions, resolve, submit
from ._scene import package_scene
from ._tasks import NodeInfo, TaskResult, render_arguments

_Key = tuple[str, str, int | None]


def job_record(task: Submitted, result: TaskResult, method: str, spec: dict[str, Any]) -> tuple[dict[str, Any], Image]:
    """The report's record of one job run as a task: the same fields as the service's (the spec with what
    dacrt-render filled in; timings from its statistics, queued_ms from submission to the task's start, load_ms
    the dacrt-render process's time outside render(): start, load and write), plus the node."""
    statistics = json.loads(result.stats)
    totals, rendered = statistics["totals"], statistics["job"]
    image = read_exr(result.exr)
    # The job as dacrt-render ran it (defaults filled in, as the service echoes its spec; sceneId as scene_id()).
    filled = ("width", "height", "spp", "bounces", "method", "threads", "aovs")
    spec = {**spec, **{key: rendered[key] for key in filled}, "seed": str(rendered["seed"])}
    process_ms = (result.process_ended_at - result.process_started_at) * 1000.0
    timings = {
        "queued_ms": max(0.0, (result.started_at - task.submitted_at) * 1000.0),
        "load_ms": max(0.0, process_ms - float(totals["total_ms"])),
        "render_ms": float(totals["total_ms"]),
        "build_ms": float(totals["build_ms"]),
        "trace_ms": float(totals["trace_ms"]),
        "shade_ms": float(totals["shade_ms"]),
        "write_ms": 0.0,
    }
    record: dict[str, Any] = {
        "job_id": f"ray:{task.ref.task_id().hex()}",
        "method": method,
        "spec": spec,
        "timings": timings,
        "counters": {name: int(totals[name]) for name in COUNTERS},
        "rays_per_second": float(totals["rays_per_second"]),
        "image_checksum": image.pixel_checksum(),
        "node": asdict(result.node),
    }
    return record, image


class RayRunner(BaseRunner):
    """The scene set's jobs as Ray tasks on the cluster this process is connected to: each scene is put into
    the object store once, every planned job is submitted by ``start`` and its result taken in the report's
    order."""

    def __init__(self, options: TaskOptions | None = None, log: Callable[[str], None] = lambda _: None) -> None:
        super().__init__(log)
        self.options = options or TaskOptions()
        self._cluster = cluster_info()
        require_cpus(self.options.cpus)
        self._scenes: dict[str, Any] = {}
        self._queued: dict[_Key, deque[Submitted]] = {}
        self._scene_hashes: dict[str, str] = {}
        self._nodes: dict[str, NodeInfo] = {}

    def _submit(self, entry: SceneEntry, method: str, spp: int | None) -> Submitted:
        if entry.scene not in self._scenes:
            self._scenes[entry.scene] = import_ray().put(package_scene(entry.scene))
        job = entry.job(entry.scene, method, spp)
        arguments = render_arguments(job, threads=max(1, int(self.options.cpus)))
        label = f"{entry.name}/{method}/{job.spp if job.spp is not None else 'default'} spp"
        return submit(self._scenes[entry.scene], arguments, None, label, self.options)

    def start(self, entries: Sequence[SceneEntry], methods: Sequence[str], repeat: int) -> None:
        count = 0
        for entry in entries:
            for method, spp in self.planned_renders(entry, methods, repeat):
                self._queued.setdefault((entry.name, method, spp), deque()).append(self._submit(entry, method, spp))
                count += 1
        self.log(f"{count} jobs submitted to {self._cluster.describe()}")

    def scene_id(self, entry: SceneEntry) -> str:
        """A built-in scene's name (as the service's id); a file's hash as dacrt-render wrote it (dacrt/sceneHash)
        once a job of the entry has run."""
        return self._scene_hashes.get(entry.scene, entry.scene)

    def render(self, entry: SceneEntry, method: str, spp: int | None = None) -> tuple[dict[str, Any], Image]:
        queue = self._queued.get((entry.name, method, spp))
        task = queue.popleft() if queue else self._submit(entry, method, spp)
        result = resolve(task, self.options.max_retries)
        spec = entry.job(self.scene_id(entry), method, spp).to_json_dict()
        record, image = job_record(task, result, method, spec)
        if entry.is_file:
            self._scene_hashes.setdefault(entry.scene, str(image.attributes.get("dacrt/sceneHash", entry.scene)))
            record["spec"]["sceneId"] = self._scene_hashes[entry.scene]
        self._nodes.setdefault(result.node.node_id, result.node)
        self.log(f"{entry.name}: {method}{f' at {spp} spp' if spp else ''} ran on {result.node.describe()}")
        return record, image

    def describe(self) -> dict[str, Any]:
        return {"ray": {"address": self._cluster.address, "cluster_nodes": self._cluster.nodes,
                        "cluster_cpus": self._cluster.cpus, "cpus_per_task": self.options.cpus,
                        "nodes": [asdict(n) for n in self._nodes.values()]}}  # fmt: skip
