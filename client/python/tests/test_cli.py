"""The `dacrt` command against the real server (Typer's CliRunner): every command, --json, errors, exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

import dacrt
from dacrt.cli import app

from .conftest import tiny_job

SMALL = ["--width", "16", "--height", "16", "--spp", "1", "--bounces", "2"]


def test_render_writes_every_output(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out, stats, preview = tmp_path / "c.exr", tmp_path / "c.json", tmp_path / "c.png"
    code, stdout, stderr = run("render", "cornell", *SMALL, "--method", "afra", "--out", str(out),
                               "--stats", str(stats), "--preview", str(preview), "--name", "cli")
    assert code == 0, stderr
    assert dacrt.read_exr(out).attributes["dacrt/method"] == "afra"
    assert json.loads(stats.read_text())["job"]["method"] == "afra"
    assert preview.read_bytes().startswith(b"\x89PNG")
    assert "succeeded" in stderr and f"image: {out}" in stdout


def test_render_uploads_a_file_and_answers_json(run, bunny: Path, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    code, stdout, stderr = run("--json", "render", str(bunny), *SMALL, "--environment", "1",
                               "--out", str(tmp_path / "b.exr"))
    assert code == 0, stderr
    answer = json.loads(stdout)
    assert answer["job"]["state"] == "JOB_STATE_SUCCEEDED"
    assert answer["job"]["spec"]["environment"]["radiance"] == {"x": 1.0, "y": 1.0, "z": 1.0}
    assert Path(answer["files"]["image"]).is_file()


@pytest.mark.parametrize(
    ("args", "code", "named"),
    [
        (["render", "cornell", "--width", "9000"], 1, "width"),  # refused by the server: its field and message
        (["render", "cornell", "--camera", "7"], 1, "camera.index"),
        (["render", "f" * 64], 1, "sceneId"),
        (["render", "missing.glb"], 2, "missing.glb"),  # bad arguments: 2
        (["render", "cornell", "--method", "fast"], 2, "--method"),
        (["render", "cornell", "--environment", "1,2"], 2, "--environment"),
        (["render", "cornell", "--label", "nokey"], 2, "--label"),
        (["jobs", "list", "--state", "sleeping"], 2, "--state"),
        (["jobs", "show", "0" * 32], 1, "not_found"),
        (["scenes", "rm", "cornell"], 1, "conflict"),
    ],
)
def test_errors_name_the_problem_and_exit(run, args: list[str], code: int, named: str) -> None:  # type: ignore[no-untyped-def]
    exit_code, _, stderr = run(*args)
    assert exit_code == code, stderr
    assert named in stderr
    if code == 1:
        lines = [line for line in stderr.splitlines() if line.startswith("dacrt: error:")]
        assert len(lines) == 1, stderr


def test_scenes_upload_list_rm(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from .scenes import write_quad_gltf

    folder = tmp_path / "quad"
    folder.mkdir()
    gltf = write_quad_gltf(folder, buffer_uri="buffers/q.bin")
    code, stdout, stderr = run("scenes", "upload", str(gltf), "--name", "cli-quad")
    assert code == 0, stderr
    scene_id = stdout.strip()
    code, stdout, _ = run("scenes", "list", "--json")
    assert code == 0 and scene_id in {s["id"] for s in json.loads(stdout)}
    code, stdout, _ = run("scenes", "list")
    assert code == 0 and "cli-quad" in stdout and stdout.startswith("ID")
    code, _, stderr = run("scenes", "rm", scene_id)
    assert code == 0, stderr
    code, stdout, _ = run("--json", "scenes", "list")
    assert scene_id not in {s["id"] for s in json.loads(stdout)}


def test_jobs_list_show_watch_cancel(run, server: dacrt.LocalServer) -> None:  # type: ignore[no-untyped-def]
    with dacrt.Client(server.url) as client:
        done = client.submit(tiny_job(name="cli-jobs"))
        client.wait(done.id, progress=False)
        queued = client.submit(tiny_job(name="cli-jobs", width=1024, height=1024, spp=64, priority=-100))
    code, stdout, _ = run("jobs", "list", "--name", "cli-jobs", "--json")
    assert code == 0 and {j["id"] for j in json.loads(stdout)} == {done.id, queued.id}
    code, stdout, _ = run("jobs", "list", "--name", "cli-jobs", "--state", "succeeded")
    assert code == 0 and done.id in stdout and queued.id not in stdout
    code, stdout, _ = run("jobs", "show", done.id)
    assert code == 0 and "succeeded" in stdout and "history" not in stdout and "render" in stdout
    code, stdout, _ = run("jobs", "watch", done.id, "--json")
    assert code == 0 and json.loads(stdout.splitlines()[-1])["state"] == "JOB_STATE_SUCCEEDED"
    code, stdout, _ = run("jobs", "cancel", queued.id)
    assert code == 0 and queued.id in stdout
    code, _, stderr = run("jobs", "watch", queued.id)
    assert code == 1 and "cancelled" in stderr  # a job that did not succeed: exit 1
    code, _, stderr = run("jobs", "cancel", queued.id)
    assert code == 1 and "conflict" in stderr
    code, stdout, _ = run("jobs", "requeue", queued.id, "--json")
    assert code == 0 and json.loads(stdout)[0]["state"] in ("JOB_STATE_QUEUED", "JOB_STATE_RUNNING")
    code, _, stderr = run("jobs", "rm", queued.id)
    assert code == 1 and "cancel" in stderr  # not finished: refused (409), naming the way out
    run("jobs", "cancel", queued.id)
    with dacrt.Client(server.url) as client:
        client.wait(queued.id, progress=False, raise_on_failure=False)
    code, _, stderr = run("jobs", "rm", queued.id, done.id)
    assert code == 0, stderr
    code, stdout, _ = run("jobs", "list", "--name", "cli-jobs", "--json")
    assert json.loads(stdout) == []


def test_methods(run) -> None:  # type: ignore[no-untyped-def]
    code, stdout, _ = run("methods")
    assert code == 0 and "embree" in stdout and "spp" in stdout
    code, stdout, _ = run("methods", "--json")
    assert [m["name"] for m in json.loads(stdout)] == ["afra", "ours", "embree"]


def test_token_option_and_env(server_binary: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DACRT_TOKEN", raising=False)
    runner = CliRunner()
    with dacrt.LocalServer(server_binary, data_dir=tmp_path / "d", token="cli-secret") as server:
        refused = runner.invoke(app, ["--server", server.url, "scenes", "list"])
        assert refused.exit_code == 1 and "unauthenticated" in refused.stderr
        assert "cli-secret" not in refused.stderr + refused.stdout
        ok = runner.invoke(app, ["--server", server.url, "--token", "cli-secret", "scenes", "list"])
        assert ok.exit_code == 0 and "cornell" in ok.stdout
        env = runner.invoke(app, ["scenes", "list"], env={"DACRT_SERVER": server.url, "DACRT_TOKEN": "cli-secret"})
        assert env.exit_code == 0, env.stderr


@pytest.mark.parametrize(("interactive", "answer", "cancelled"), [(True, "y\n", True), (True, "n\n", False),
                                                                  (False, "", False)])
def test_ctrl_c_asks_whether_to_cancel(run, server: dacrt.LocalServer, monkeypatch: pytest.MonkeyPatch,  # type: ignore[no-untyped-def]
                                       interactive: bool, answer: str, cancelled: bool) -> None:
    import dacrt.cli

    def interrupted(self: dacrt.Client, job_id: str, **kwargs: object) -> dacrt.Job:
        raise KeyboardInterrupt

    monkeypatch.setattr(dacrt.cli, "_interactive", lambda: interactive)
    monkeypatch.setattr(dacrt.Client, "wait", interrupted)
    name = f"ctrl-c-{interactive}-{answer.strip()}"
    result = CliRunner().invoke(app, ["render", "cornell", "--width", "1024", "--height", "1024", "--spp", "64",
                                      "--priority", "-100", "--name", name], input=answer)
    assert result.exit_code == 130, result.stderr
    with dacrt.Client(server.url) as client:
        [job] = client.jobs(name=name)
        assert (job.state in (dacrt.JobState.CANCELLED, dacrt.JobState.CANCELLING)) == cancelled
        if not cancelled:
            assert "dacrt jobs cancel" in result.stderr
            client.cancel(job.id)
