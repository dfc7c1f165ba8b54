"""docker/kubernetes/ checked offline (no cluster runs here): the PersistentVolumeClaim and every pod template of
the RayCluster against the Kubernetes 1.30 API schema (kubernetes-validate, strict: unknown fields fail), the
KubeRay fields the operator needs, Ray's version against the client's pin, and the RayJob's entrypoint parsed by
the `dacrt render` command itself. What the KubeRay CRD's own schema would add is not checked."""

from __future__ import annotations

import shlex
import tomllib
from pathlib import Path
from typing import Any

import pytest
import typer
import yaml

from dacrt.cli import app

from .conftest import REPO

kubernetes_validate = pytest.importorskip(
    "kubernetes_validate", reason="not installed: pip install -r scripts/requirements-kubernetes.txt"
)

FOLDER = REPO / "docker" / "kubernetes"
KUBERNETES = "1.30"


def _documents(name: str) -> list[dict[str, Any]]:
    return [d for d in yaml.safe_load_all((FOLDER / name).read_text()) if d]


def _cluster() -> dict[str, Any]:
    return next(d for d in _documents("raycluster.yaml") if d["kind"] == "RayCluster")


def _templates(cluster: dict[str, Any]) -> dict[str, dict[str, Any]]:
    spec = cluster["spec"]
    groups = {g["groupName"]: g["template"] for g in spec["workerGroupSpecs"]}
    return {"head": spec["headGroupSpec"]["template"], **groups}


def test_core_objects_and_pod_templates_are_valid_kubernetes() -> None:
    for document in _documents("raycluster.yaml"):
        if document["apiVersion"] != "ray.io/v1":
            kubernetes_validate.validate(document, KUBERNETES, strict=True)
    for name, template in _templates(_cluster()).items():
        wrapped = {"apiVersion": "v1", "kind": "PodTemplate", "metadata": {"name": name}, "template": template}
        kubernetes_validate.validate(wrapped, KUBERNETES, strict=True)


def test_raycluster_runs_the_pinned_ray_in_the_projects_image() -> None:
    cluster = _cluster()
    pyproject = tomllib.loads((REPO / "client" / "python" / "pyproject.toml").read_text())
    pinned = next(r for r in pyproject["project"]["optional-dependencies"]["ray"] if r.startswith("ray=="))
    assert cluster["apiVersion"] == "ray.io/v1" and cluster["spec"]["rayVersion"] == pinned.removeprefix("ray==")
    assert cluster["spec"]["authOptions"]["mode"] == "token"
    head = cluster["spec"]["headGroupSpec"]
    groups = [head, *cluster["spec"]["workerGroupSpecs"]]
    for group in groups:  # KubeRay's rayStartParams is a map of strings
        assert all(isinstance(v, str) for v in group["rayStartParams"].values())
    assert head["rayStartParams"]["num-cpus"] == "0"
    for group in cluster["spec"]["workerGroupSpecs"]:
        assert group["minReplicas"] <= group["replicas"] <= group["maxReplicas"]
    images = {c["image"] for t in _templates(cluster).values() for c in t["spec"]["containers"]}
    assert len(images) == 1, images  # head and workers: the one image of docker/Dockerfile


def test_rayjob_entrypoint_is_a_dacrt_render_the_command_accepts() -> None:
    cluster = _cluster()
    (job,) = _documents("rayjob.yaml")
    assert job["apiVersion"] == "ray.io/v1" and job["kind"] == "RayJob"
    assert job["spec"]["clusterSelector"] == {"ray.io/cluster": cluster["metadata"]["name"]}
    words = shlex.split(job["spec"]["entrypoint"])
    assert words[:2] == ["dacrt", "render"] and words[words.index("--ray") + 1] == "auto"
    command = typer.main.get_command(app)
    assert isinstance(command, typer.core.TyperGroup)
    context = command.commands["render"].make_context("render", words[2:])  # parses and converts, runs nothing
    mounts = [m["mountPath"] for c in cluster["spec"]["headGroupSpec"]["template"]["spec"]["containers"]
              for m in c.get("volumeMounts", [])]  # fmt: skip
    for name in ("scene", "out", "stats", "preview"):  # the driver runs on the head: its files are on its volume
        assert any(str(context.params[name]).startswith(m + "/") for m in mounts), (name, context.params[name])
    assert Path(str(context.params["scene"])).suffix == ".glb"
