"""One render spread over a Ray cluster: the job's samples cut into contiguous ranges, one task each, merged
exactly by dacrt-merge on the driver.

Ray does the distributed part: it places the tasks, moves the scene (put into the object store once) to the
nodes that run them and the parts back, and runs a task again (``max_retries``) when its worker or node dies.
A task whose dacrt-render fails (a scene that does not load, a bad option) is not retried: it would fail again,
so the render ends at once with that task's node and dacrt-render's message."""

from __future__ import annotations

import json
import os
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..models import RenderJob
from ._cluster import ClusterInfo, DistributedError, cluster_info, import_ray, require_cpus
from ._merge import find_merge_program, merge_parts
from ._scene import ScenePackage, package_scene
from ._tasks import NodeInfo, RenderTaskError, TaskResult, render_arguments, run_dacrt_render

#: dacrt-render's --spp default, used when the job leaves spp unset (the ranges need the total).
DEFAULT_SPP = 16
DEFAULT_MAX_RETRIES = 3


def sample_ranges(spp: int, tasks: int) -> list[tuple[int, int]]:
    """``tasks`` contiguous (begin, count) ranges covering [0, spp), the first ``spp % tasks`` one sample longer."""
    if spp < 1:
        raise ValueError(f"--spp {spp}: at least 1")
    if not 1 <= tasks <= spp:
        raise ValueError(f"--tasks {tasks}: between 1 and the job's {spp} samples per pixel")
    base, extra = divmod(spp, tasks)
    ranges, begin = [], 0
    for index in range(tasks):
        count = base + (1 if index < extra else 0)
        ranges.append((begin, count))
        begin += count
    return ranges


_REMOTE: Any = None


def _remote() -> Any:
    global _REMOTE
    if _REMOTE is None:
        _REMOTE = import_ray().remote(run_dacrt_render)
    return _REMOTE


@dataclass(frozen=True)
class TaskOptions:
    """How each task runs: the CPUs Ray reserves for it (dacrt-render gets as many threads unless the job sets
    threads), the retries after a lost worker or node, and the dacrt-render to run on the nodes (None: each
    node's $DACRT_RENDER_EXE, build/cli/dacrt-render or PATH)."""

    cpus: float = 1
    max_retries: int = DEFAULT_MAX_RETRIES
    render_program: str | None = None


@dataclass
class Submitted:
    ref: Any
    label: str
    sample_range: tuple[int, int] | None
    submitted_at: float


def submit(
    scene: Any,
    arguments: list[str],
    sample_range: tuple[int, int] | None,
    label: str,
    options: TaskOptions,
    preview: bool = False,
) -> Submitted:
    """One dacrt-render task (``scene``: the ObjectRef of a ScenePackage)."""
    ref = _remote().options(
        num_cpus=options.cpus, max_retries=options.max_retries, retry_exceptions=False, name=f"dacrt-render {label}"
    ).remote(scene, arguments, sample_range, options.render_program, label, preview)
    return Submitted(ref=ref, label=label, sample_range=sample_range, submitted_at=time.time())


def task_error(error: BaseException, label: str, max_retries: int) -> DistributedError:
    """One line naming the task, and its node and dacrt-render's message where the task got to run it."""
    ray = import_ray()
    if isinstance(error, ray.exceptions.RayTaskError):
        cause = error.cause
        if isinstance(cause, RenderTaskError):
            return DistributedError(str(cause))
        return DistributedError(f"task {label}: {type(cause).__name__}: {cause}")
    text = str(error).strip()
    first = text.splitlines()[0] if text else ""
    return DistributedError(f"task {label} failed after {max_retries} retries: {type(error).__name__}: {first}")


def resolve(task: Submitted, max_retries: int) -> TaskResult:
    ray = import_ray()
    try:
        result: TaskResult = ray.get(task.ref)
    except ray.exceptions.RayError as error:
        raise task_error(error, task.label, max_retries) from None
    return result


@dataclass(frozen=True)
class PartTiming:
    """Where and when one task ran (wall-clock seconds, time.time(): the node's clock for the task's times)."""

    label: str
    sample_range: tuple[int, int] | None
    node: NodeInfo
    submitted_at: float
    started_at: float
    process_started_at: float
    process_ended_at: float
    received_at: float
    render_ms: float  # dacrt-render's totals.total_ms: the render() call, without loading and writing

    @classmethod
    def of(cls, task: Submitted, result: TaskResult, received_at: float) -> PartTiming:
        totals = json.loads(result.stats).get("totals", {})
        return cls(label=task.label, sample_range=result.sample_range, node=result.node,
                   submitted_at=task.submitted_at, started_at=result.started_at,
                   process_started_at=result.process_started_at, process_ended_at=result.process_ended_at,
                   received_at=received_at, render_ms=float(totals.get("total_ms", 0.0)))  # fmt: skip

    @property
    def samples(self) -> int:
        return self.sample_range[1] if self.sample_range is not None else 0


def gather(
    tasks: Sequence[Submitted], max_retries: int, on_result: Callable[[Submitted, TaskResult, float], None]
) -> None:
    """Waits for every task, handing each result over as it arrives; the first failure cancels the others and
    raises a DistributedError naming the task (so does Ctrl-C, after cancelling them)."""
    ray = import_ray()
    pending = {t.ref: t for t in tasks}
    try:
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                task = pending.pop(ref)
                on_result(task, resolve(task, max_retries), time.time())
    except BaseException:
        for ref in pending:
            ray.cancel(ref)
        raise


@dataclass
class DistributedRender:
    """What a distributed render did: the files it wrote, the merged statistics, and each task's timing."""

    scene: str
    spp: int
    cluster: ClusterInfo
    parts: list[PartTiming]
    files: dict[str, Path]
    statistics: dict[str, Any]
    put_seconds: float
    merge_seconds: float
    wall_seconds: float
    scene_bytes: int = 0
    arguments: list[str] = field(default_factory=list)

    @property
    def nodes(self) -> list[NodeInfo]:
        seen: dict[str, NodeInfo] = {}
        for part in self.parts:
            seen.setdefault(part.node.node_id, part.node)
        return list(seen.values())

    def to_json_dict(self) -> dict[str, Any]:
        document = asdict(self)
        document["files"] = {kind: str(path) for kind, path in self.files.items()}
        document["nodes"] = [asdict(node) for node in self.nodes]
        return document


def render(
    scene: str | os.PathLike[str],
    job: RenderJob,
    out: Path,
    *,
    tasks: int | None = None,
    stats: Path | None = None,
    preview: Path | None = None,
    options: TaskOptions | None = None,
    merge_program: str | os.PathLike[str] | None = None,
    on_part: Callable[[PartTiming], None] | None = None,
) -> DistributedRender:
    """Renders ``scene`` (a .glb or .gltf file, or a built-in scene's name) with ``job``'s settings on the Ray
    cluster this process is connected to (see ``connected``), in ``tasks`` sample ranges (default: one per
    ``options.cpus`` CPUs of the cluster), and writes what a local render writes: ``out`` (the EXR with its
    dacrt/* attributes), ``stats`` and ``preview``. ``on_part`` is called on the driver as each part arrives."""
    options = options or TaskOptions()
    ray = import_ray()
    started = time.monotonic()
    cluster = cluster_info()
    require_cpus(options.cpus)
    spp = job.spp if job.spp is not None else DEFAULT_SPP
    if tasks is None:
        tasks = max(1, min(spp, int(cluster.cpus // options.cpus) if options.cpus > 0 else 1))
    ranges = sample_ranges(spp, tasks)
    find_merge_program(merge_program)  # before any work, so that a missing dacrt-merge costs nothing
    package: ScenePackage = package_scene(scene)
    for target in (out, stats, preview):
        if target is not None:
            target.parent.mkdir(parents=True, exist_ok=True)
    arguments = render_arguments(job.model_copy(update={"spp": spp}), threads=max(1, int(options.cpus)))

    put_started = time.monotonic()
    scene_ref = ray.put(package)
    put_seconds = time.monotonic() - put_started
    submitted = [
        submit(scene_ref, arguments, (begin, count), f"{index + 1}/{tasks} (samples {begin}..{begin + count - 1})",
               options)
        for index, (begin, count) in enumerate(ranges)
    ]  # fmt: skip
    results: dict[int, TaskResult] = {}
    timings: dict[int, PartTiming] = {}
    order = {id(task): index for index, task in enumerate(submitted)}

    def arrived(task: Submitted, result: TaskResult, received_at: float) -> None:
        index = order[id(task)]
        results[index] = result
        timings[index] = PartTiming.of(task, result, received_at)
        if on_part is not None:
            on_part(timings[index])

    gather(submitted, options.max_retries, arrived)

    merge_started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="dacrt-merge-") as folder:
        work = Path(folder)
        part_files, stats_files = [], []
        for index in range(len(ranges)):
            part_files.append(work / f"part-{index:04d}.exr")
            stats_files.append(work / f"part-{index:04d}.json")
            part_files[-1].write_bytes(results[index].exr)
            stats_files[-1].write_bytes(results[index].stats)
        merged_stats = stats if stats is not None else work / "merged.json"
        merge_parts(part_files, out, stats=stats_files, stats_out=merged_stats, preview=preview,
                    program=merge_program)  # fmt: skip
        statistics: dict[str, Any] = json.loads(merged_stats.read_text())
    merge_seconds = time.monotonic() - merge_started
    files = {"image": out}
    if stats is not None:
        files["stats"] = stats
    if preview is not None:
        files["preview"] = preview
    return DistributedRender(
        scene=package.name, spp=spp, cluster=cluster, parts=[timings[i] for i in range(len(ranges))], files=files,
        statistics=statistics, put_seconds=put_seconds, merge_seconds=merge_seconds,
        wall_seconds=time.monotonic() - started, scene_bytes=package.size_bytes, arguments=arguments,
    )  # fmt: skip
