"""Connecting to Ray, and the errors of work run on it."""

from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from .._errors import DacrtError


class DistributedError(DacrtError):
    """Work on Ray that could not be done: Ray missing or unreachable, a task that failed after its retries
    (the message names the task, its node and the error), a merge that was refused."""


@dataclass(frozen=True)
class ClusterInfo:
    address: str
    nodes: int
    cpus: float

    def describe(self) -> str:
        return f"Ray at {self.address}: {self.nodes} node(s), {self.cpus:g} CPUs"


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise DistributedError("Ray is not installed: pip install 'dacrt[ray]' (or './client/python[ray]')") from None
    return ray


def cluster_info() -> ClusterInfo:
    ray = import_ray()
    nodes = [n for n in ray.nodes() if n.get("Alive")]
    context = ray.get_runtime_context()
    return ClusterInfo(address=str(context.gcs_address), nodes=len(nodes),
                       cpus=float(ray.cluster_resources().get("CPU", 0.0)))  # fmt: skip


def require_cpus(cpus: float) -> None:
    """Refuses tasks of ``cpus`` CPUs that no node of the cluster can run (Ray would wait for one forever)."""
    ray = import_ray()
    largest = max((float(n.get("Resources", {}).get("CPU", 0.0)) for n in ray.nodes() if n.get("Alive")), default=0.0)
    if largest < cpus:
        raise DistributedError(f"--cpus-per-task {cpus:g}: no node of the cluster has that many CPUs (the largest has "
                               f"{largest:g})")  # fmt: skip


@contextlib.contextmanager
def connected(address: str) -> Iterator[ClusterInfo]:
    """Ray for the duration of the block: ``auto`` is ray.init()'s own search: the cluster of $RAY_ADDRESS (as in a
    Ray job), else the one `ray start` started on this machine, else a new local Ray instance with one worker per
    CPU; any other value is a cluster's address (HOST:PORT, or ray://HOST:10001 for Ray Client). A process
    already connected to Ray keeps that connection."""
    ray = import_ray()
    if ray.is_initialized():
        yield cluster_info()
        return
    try:
        ray.init(address=None if address == "auto" else address, logging_level=logging.WARNING, log_to_driver=False)
    except (ConnectionError, ValueError, RuntimeError) as error:
        raise DistributedError(f"--ray {address}: cannot connect to Ray: {error}") from None
    try:
        yield cluster_info()
    finally:
        ray.shutdown()
