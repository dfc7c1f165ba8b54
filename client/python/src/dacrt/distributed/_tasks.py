"""What one Ray task does: write the scene into a temporary folder of its node, run dacrt-render there (for a
sample range, or the whole job) and answer the EXR and statistics it wrote, with the node it ran on.

This module is imported on every node that runs a task (Ray pickles the task function by reference), so it
imports nothing heavier than the standard library and the package's own program lookup."""

from __future__ import annotations

import socket
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from .._server import find_program
from ..models import RenderJob
from ._scene import ScenePackage

RENDER_PROGRAM = "dacrt-render"
RENDER_PROGRAM_ENV = "DACRT_RENDER_EXE"


class RenderTaskError(Exception):
    """dacrt-render could not run or failed in a task; the message names the task, the node and the error."""


@dataclass(frozen=True)
class NodeInfo:
    node_id: str
    hostname: str
    ip: str

    def describe(self) -> str:
        return f"{self.hostname} ({self.ip}, node {self.node_id[:12]})"


@dataclass(frozen=True)
class TaskResult:
    label: str
    sample_range: tuple[int, int] | None  # (begin, count); None: the whole job
    node: NodeInfo
    exr: bytes
    stats: bytes
    #: wall-clock seconds (time.time() on the node) the task started and dacrt-render started and ended
    started_at: float
    process_started_at: float
    process_ended_at: float
    #: the tone-mapped PNG preview, when the task was asked for one (a frame of a sequence)
    preview: bytes | None = None


def render_arguments(job: RenderJob, threads: int) -> list[str]:
    """dacrt-render's options for the job's settings (its scene_id, name, labels and priority are the service's
    and not used here); --threads ``threads`` unless the job sets its own."""
    args: list[str] = []
    for option, value in (("--width", job.width), ("--height", job.height), ("--spp", job.spp),
                          ("--bounces", job.bounces), ("--method", job.method), ("--seed", job.seed)):  # fmt: skip
        if value is not None:
            args += [option, str(value)]
    args += ["--threads", str(job.threads if job.threads is not None else threads)]
    camera = job.camera
    if camera is not None and camera.index is not None:
        args += ["--camera", str(camera.index)]
    if camera is not None and camera.pose is not None:
        pose = camera.pose
        args += ["--eye", f"{pose.eye.x},{pose.eye.y},{pose.eye.z}",
                 "--target", f"{pose.target.x},{pose.target.y},{pose.target.z}"]  # fmt: skip
        if pose.up is not None:
            args += ["--up", f"{pose.up.x},{pose.up.y},{pose.up.z}"]
        if pose.fov_y_degrees is not None:
            args += ["--fov", str(pose.fov_y_degrees)]
    environment = job.environment
    if environment is not None and environment.auto:
        args += ["--environment", "auto"]
    elif environment is not None and environment.radiance is not None:
        r = environment.radiance
        args += ["--environment", f"{r.x},{r.y},{r.z}"]
    else:
        # The service's default is a black environment; dacrt-render's own is auto (a white sky for a scene
        # without lights), so say black, or the two would render different images of one job.
        args += ["--environment", "0"]
    if job.aovs:
        args.append("--aovs")
    return args


def this_node() -> NodeInfo:
    import ray

    ip: str = ray.util.get_node_ip_address()  # type: ignore[no-untyped-call]
    return NodeInfo(node_id=ray.get_runtime_context().get_node_id(), hostname=socket.gethostname(), ip=ip)


def _error_lines(stderr: str, limit: int = 4) -> str:
    """The last lines of dacrt-render's stderr that are not its progress bar."""
    lines = [line.strip() for line in stderr.replace("\r", "\n").splitlines() if line.strip()]
    return " / ".join(lines[-limit:]) or "(nothing on stderr)"


def run_dacrt_render(
    scene: ScenePackage,
    arguments: list[str],
    sample_range: tuple[int, int] | None,
    program: str | None,
    label: str,
    preview: bool = False,
) -> TaskResult:
    """The body of a task: runs ``program`` (else $DACRT_RENDER_EXE, a build/cli/dacrt-render above the
    working folder or this package, or dacrt-render on PATH, as found on this node); with ``preview``, also
    answers its PNG preview."""
    started_at = time.time()
    node = this_node()
    where = f"task {label} on {node.describe()}"
    found = find_program(RENDER_PROGRAM, "cli", RENDER_PROGRAM_ENV, program)
    if found is None:
        named = f"{program} is not an executable file" if program else (
            f"no {RENDER_PROGRAM}: set {RENDER_PROGRAM_ENV} or put it on PATH")  # fmt: skip
        raise RenderTaskError(f"{where}: {named}")
    with tempfile.TemporaryDirectory(prefix="dacrt-task-") as folder:
        work = Path(folder)
        scene_arg = scene.write(work / "scene")
        command = [str(found), scene_arg, *arguments, "--out", str(work / "part.exr"), "--stats",
                   str(work / "part.json")]  # fmt: skip
        if sample_range is not None:
            command += ["--sample-begin", str(sample_range[0]), "--sample-count", str(sample_range[1])]
        if preview:
            command += ["--preview", str(work / "part.png")]
        process_started_at = time.time()
        try:
            done = subprocess.run(command, capture_output=True, text=True, cwd=work, check=False)
        except OSError as error:
            raise RenderTaskError(f"{where}: cannot run {found}: {error}") from None
        process_ended_at = time.time()
        if done.returncode != 0:
            raise RenderTaskError(f"{where}: {RENDER_PROGRAM} exited with status {done.returncode} on scene "
                                  f"{scene.name}: {_error_lines(done.stderr)}")  # fmt: skip
        return TaskResult(
            label=label, sample_range=sample_range, node=node,
            exr=(work / "part.exr").read_bytes(), stats=(work / "part.json").read_bytes(),
            started_at=started_at, process_started_at=process_started_at, process_ended_at=process_ended_at,
            preview=(work / "part.png").read_bytes() if preview else None,
        )  # fmt: skip
