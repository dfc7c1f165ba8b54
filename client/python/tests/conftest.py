"""Fixtures: the real dacrt-server binary on free ports (one per session where a test does not need its own)."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

import dacrt
from dacrt import LocalServer, find_server_binary

REPO = Path(__file__).resolve().parents[3]
OPENAPI = REPO / "proto" / "openapi.yaml"


def shared_scenes() -> Path:
    return Path(os.environ.get("DACRT_SHARED", REPO.parent / "shared")) / "scenes"


@pytest.fixture(scope="session")
def server_binary() -> Path:
    binary = find_server_binary(os.environ.get("DACRT_SERVER_EXE") or REPO / "build" / "server" / "dacrt-server")
    if binary is None:
        pytest.skip("no dacrt-server binary: build the project (bash scripts/build.sh) or set DACRT_SERVER_EXE")
    return binary


@pytest.fixture(scope="session")
def render_binary() -> Path:
    candidate = Path(os.environ.get("DACRT_RENDER_EXE") or REPO / "build" / "cli" / "dacrt-render")
    if not candidate.is_file():
        found = shutil.which("dacrt-render")
        if found is None:
            pytest.skip("no dacrt-render binary: build the project or set DACRT_RENDER_EXE")
        candidate = Path(found)
    return candidate


@pytest.fixture(scope="session")
def server(server_binary: Path, tmp_path_factory: pytest.TempPathFactory) -> Iterator[LocalServer]:
    """One server for the tests that share it: two workers so that a long job does not hold up the others."""
    data = tmp_path_factory.mktemp("shared-server") / "data"
    with LocalServer(server_binary, data_dir=data, extra_args=["--workers", "2"]) as running:
        yield running


@pytest.fixture()
def client(server: LocalServer) -> Iterator[dacrt.Client]:
    with dacrt.Client(server.url, timeout=30) as c:
        yield c


@pytest.fixture()
def run(server: LocalServer, monkeypatch: pytest.MonkeyPatch):  # type: ignore[no-untyped-def]
    """The `dacrt` command against the shared server (Typer's CliRunner): run(*args) -> (exit code, stdout,
    stderr)."""
    from typer.testing import CliRunner

    from dacrt.cli import app

    monkeypatch.setenv("DACRT_SERVER", server.url)
    monkeypatch.delenv("DACRT_TOKEN", raising=False)
    runner = CliRunner()

    def invoke(*args: str) -> tuple[int, str, str]:
        result = runner.invoke(app, list(args))
        return result.exit_code, result.stdout, result.stderr

    return invoke


@pytest.fixture(scope="session")
def bunny() -> Path:
    path = shared_scenes() / "bunny.glb"
    if not path.is_file():
        pytest.skip(f"{path} is absent (the shared scenes folder is not beside the repository)")
    return path


def tiny_job(**fields: object) -> dacrt.RenderJob:
    values: dict[str, object] = {"scene_id": "cornell", "width": 16, "height": 16, "spp": 1, "bounces": 2}
    values.update(fields)
    return dacrt.RenderJob.model_validate(values)


def long_job(**fields: object) -> dacrt.RenderJob:
    """A job that runs for seconds on a 2-core machine (cancelled by the tests that use it)."""
    values: dict[str, object] = {"scene_id": "cornell", "width": 512, "height": 512, "spp": 256, "bounces": 8}
    values.update(fields)
    return dacrt.RenderJob.model_validate(values)
