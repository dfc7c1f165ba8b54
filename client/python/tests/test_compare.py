"""`dacrt compare`: a two-scene set end to end against the real server, gates, and golden reports."""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

import dacrt
from dacrt.cli import app
from dacrt.compare import GateSettings, evaluate_gates, load_scene_set, render_markdown
from dacrt.compare.gates import counter_gates, speedup_gates

from .scenes import write_quad_gltf

DATA = Path(__file__).parent / "data"

SCENE_SET = """
[defaults]
width = 24
height = 16
spp = 1
bounces = 2

[[scenes]]
name = "cornell"
scene = "cornell"
reference_spp = 8
accuracy_spp = [1, 2]

[[scenes]]
name = "quad"
scene = "quad/scene.gltf"
environment = 0.5
camera = { eye = [0, 0, 3], target = [0, 0, 0], fov = 40 }

[[scenes]]
name = "absent"
scene = "nowhere/scene.glb"
optional = true
"""


@pytest.fixture()
def scene_set(tmp_path: Path) -> Path:
    (tmp_path / "quad").mkdir()
    write_quad_gltf(tmp_path / "quad")
    path = tmp_path / "set.toml"
    path.write_text(SCENE_SET)
    return path


def _compare(*args: str, server: str | None = None) -> tuple[int, str]:
    env = {"DACRT_SERVER": server} if server else {}
    result = CliRunner().invoke(app, ["compare", *args], env=env)
    return result.exit_code, result.stderr


def test_compare_end_to_end(server: dacrt.LocalServer, scene_set: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    code, stderr = _compare("--scenes", str(scene_set), "--methods", "afra,ours", "--report", str(out),
                            "--repeat", "2", "--min-speedup", "0.01", server=server.url)
    assert code == 0, stderr
    report = json.loads((out / "report.json").read_text())
    assert report["format"] == "dacrt-compare" and report["schema_version"] == 1
    assert report["passed"] and report["machine"]["cpus"] and report["repeat"] == 2
    assert [s["name"] for s in report["scenes"]] == ["cornell", "quad"]
    assert report["skipped"] == [{"name": "absent", "reason": report["skipped"][0]["reason"]}]
    for name in ("time_per_method", "speedup", "accuracy"):
        assert (out / f"{name}.png").stat().st_size > 0 and (out / f"{name}.svg").read_text().startswith("<?xml")
    markdown = (out / "report.md").read_text()
    assert "| afra |" in markdown and "bit-identical: yes" in markdown and "Accuracy vs time" in markdown

    # The report's numbers are the server's: every run against its job's stats.json and record.
    with dacrt.Client(server.url) as client:
        for scene in report["scenes"]:
            assert scene["agreement"]["afra_ours_identical"] is True
            for method, runs in scene["runs"].items():
                assert len(runs) == 2
                for run in runs:
                    stats = client.statistics(run["job_id"])
                    job = client.job(run["job_id"])
                    assert job.spec is not None and job.spec.method == method and job.spec.width == 24
                    assert run["counters"] == {"rays": stats.totals.rays, "ray_box_tests": stats.totals.ray_box_tests,
                                               "ray_triangle_tests": stats.totals.ray_triangle_tests}
                    assert job.timings is not None and run["timings"]["trace_ms"] == job.timings.trace_ms
                    assert run["image_checksum"] == client.image(run["job_id"]).pixel_checksum()
                summary = scene["summary"][method]
                times = sorted(r["timings"]["trace_ms"] for r in runs)
                assert summary["median_ms"] == pytest.approx((times[0] + times[1]) / 2)
            medians = {m: scene["summary"][m]["median_ms"] for m in ("afra", "ours")}
            assert scene["speedups"]["afra"]["speedup"] == pytest.approx(medians["afra"] / medians["ours"])
        accuracy = report["scenes"][0]["accuracy"]
        assert accuracy["reference_spp"] == 8 and [p["spp"] for p in accuracy["series"]["ours"]] == [1, 2]
        errors = [p["rmse"] for p in accuracy["series"]["afra"]]
        assert errors[0] > errors[1] > 0  # more samples, closer to the reference

    # The same report as a baseline: the counters gate passes; a moved counter fails it (exit 3).
    baseline = tmp_path / "baseline.json"
    moved = copy.deepcopy(report)
    moved["scenes"][1]["summary"]["ours"]["counters"]["ray_box_tests"] += 1000
    baseline.write_text(json.dumps(moved))
    code, stderr = _compare("--scenes", str(scene_set), "--methods", "afra,ours", "--report", str(tmp_path / "r2"),
                            "--baseline", str(baseline), "--min-speedup", "0", "--no-plots", server=server.url)
    assert code == 3, stderr
    assert "gate counters quad: failed: ours: ray_box_tests" in stderr
    second = json.loads((tmp_path / "r2" / "report.json").read_text())
    statuses = {(g["name"], g["scene"], g["detail"].split(":")[0]): g["status"] for g in second["gates"]}
    assert statuses[("counters", "quad", "ours")] == "failed"
    assert statuses[("counters", "quad", "afra")] == "passed"
    assert statuses[("counters", "cornell", "ours")] == "passed"
    assert not second["passed"] and "**failed**" in (tmp_path / "r2" / "report.md").read_text()


def test_compare_starts_its_own_server_and_a_failing_gate_exits_non_zero(
    server_binary: Path, scene_set: Path, tmp_path: Path
) -> None:
    out = tmp_path / "report"
    code, stderr = _compare("--scenes", str(scene_set), "--methods", "afra,ours", "--report", str(out),
                            "--start-server", str(server_binary), "--min-speedup", "1000", "--no-plots")
    assert code == 3, stderr
    report = json.loads((out / "report.json").read_text())
    failed = [g for g in report["gates"] if g["status"] == "failed"]
    assert {g["name"] for g in failed} == {"speedup"} and len(failed) == 2
    assert "started" in stderr and "gate speedup cornell: failed" in stderr


@pytest.mark.parametrize(
    ("args", "named"),
    [(["--methods", "afra,fast"], "--methods"), (["--baseline", "nowhere.json"], "nowhere.json"),
     (["--time-metric", "wall"], "--time-metric")],
)
def test_compare_bad_arguments_exit_2(scene_set: Path, tmp_path: Path, args: list[str], named: str) -> None:
    code, stderr = _compare("--scenes", str(scene_set), "--report", str(tmp_path / "r"), *args)
    assert code == 2 and named in stderr


def test_scene_set_errors_name_the_entry(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('[[scenes]]\nname = "x"\nscene = "cornell"\nsize = 3\n')
    with pytest.raises(dacrt.compare.SceneSetError, match=r"entry 1 has unknown keys \['size'\]"):
        load_scene_set(bad)
    example = load_scene_set(Path(__file__).parents[1] / "examples" / "scenes.toml")
    assert [e.name for e in example.entries] == ["cornell", "bunny"]
    assert example.entries[0].accuracy_spp == [1, 2, 4, 8, 16]


# -- golden reports: report.md from a committed report.json --------------------------------------------------


def _golden_report() -> dict[str, Any]:
    return json.loads((DATA / "compare_report.json").read_text())


def test_report_markdown_matches_the_golden_file() -> None:
    report = _golden_report()
    text = render_markdown(report, ["time_per_method", "speedup", "accuracy"])
    golden = DATA / "compare_report.md"
    if os.environ.get("DACRT_UPDATE_GOLDEN"):
        golden.write_text(text)
    assert text == golden.read_text(), "report.md changed: rerun with DACRT_UPDATE_GOLDEN=1 and review the diff"


def test_speedup_gate_is_inconclusive_when_repeats_disagree() -> None:
    report = _golden_report()
    scene = report["scenes"][0]
    scene["speedups"]["afra"] = {"speedup": 0.8, "time_ratio": 1.25, "per_repeat": [0.7, 1.1, 0.8]}
    assert speedup_gates(report, 0.9)[0]["status"] == "inconclusive"
    scene["speedups"]["afra"]["per_repeat"] = [0.7, 0.85, 0.8]
    assert speedup_gates(report, 0.9)[0]["status"] == "failed"
    assert speedup_gates(report, 0.5)[0]["status"] == "passed"


def test_counter_gate_skips_a_job_that_differs_from_the_baseline() -> None:
    report = _golden_report()
    baseline = copy.deepcopy(report)
    baseline["scenes"][0]["runs"]["ours"][0]["spec"]["spp"] = 99
    gates = counter_gates(report, baseline, 0.0)
    assert any(g["status"] == "skipped" and "differs" in g["detail"] for g in gates)
    all_gates = evaluate_gates(report, GateSettings(), None)
    assert {"name": "counters", "scene": "", "status": "skipped", "detail": "no --baseline given"} in all_gates
