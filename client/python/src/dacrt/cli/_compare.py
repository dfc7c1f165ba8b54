"""`dacrt compare`: the CI job that compares methods on a scene set."""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Annotated

import typer

from .._client import Client
from .._server import LocalServer, find_server_binary
from ..compare import BaseRunner, GateSettings, SceneSetError, load_baseline, load_scene_set, run_compare
from . import _settings, app
from ._output import EXIT_GATE, EXIT_USAGE, fail, handled
from ._ray import CpusPerTask, RayAddress, RenderExe

METHODS = ("afra", "ours", "embree")


@app.command()
def compare(
    ctx: typer.Context,
    scenes: Annotated[Path, typer.Option("--scenes", help="The scene-set TOML file.")],
    report: Annotated[Path, typer.Option("--report", help="Folder for report.json, report.md and the plots.")],
    methods: Annotated[str, typer.Option(help="Comma-separated: afra, ours, embree.")] = "afra,ours,embree",
    start_server: Annotated[
        Path | None,
        typer.Option("--start-server", help="Start this dacrt-server on a free port with a temporary data folder."),
    ] = None,
    baseline: Annotated[Path | None, typer.Option(help="An earlier report.json: gate its counters.")] = None,
    repeat: Annotated[int, typer.Option(min=1, help="Renders per scene and method (medians are reported).")] = 1,
    time_metric: Annotated[str, typer.Option(help="trace_ms or render_ms of each job.")] = "trace_ms",
    gate_identical: Annotated[
        bool, typer.Option("--gate-identical/--no-gate-identical", help="Fail when afra and ours images differ.")
    ] = True,
    counter_tolerance: Annotated[
        float, typer.Option(min=0, help="Relative change of a counter against --baseline that fails.")
    ] = GateSettings.counter_tolerance,
    min_speedup: Annotated[
        float, typer.Option(min=0, help="Fail when ours vs afra speed-up (afra time / ours time) is below; 0: off.")
    ] = GateSettings.min_speedup,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the PNG and SVG plots.")] = True,
    json_output: Annotated[bool, typer.Option("--json", help="Print report.json on stdout.")] = False,
    ray: RayAddress = None,
    render_exe: RenderExe = None,
    cpus_per_task: CpusPerTask = 1,
) -> None:
    """Render every scene of a scene set with every method; write report.json, report.md and plots; exit 3 when
    a gate fails."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    chosen = [m.strip() for m in methods.split(",") if m.strip()]
    bad = [m for m in chosen if m not in METHODS]
    if bad or not chosen:
        raise typer.BadParameter(f"{methods!r}: a comma-separated list of {', '.join(METHODS)}", param_hint="--methods")
    if time_metric not in ("trace_ms", "render_ms"):
        raise typer.BadParameter(f"{time_metric!r}: trace_ms or render_ms", param_hint="--time-metric")
    try:
        scene_set = load_scene_set(scenes)
        old = load_baseline(baseline) if baseline is not None else None
    except (SceneSetError, ValueError) as error:
        raise fail(str(error), EXIT_USAGE) from None
    if start_server is not None and settings.server is not None and ctx.find_root().params.get("server"):
        output.info("dacrt: --start-server given: not using --server")
    if ray is not None and start_server is not None:
        raise fail("--ray runs the jobs on Ray: not with --start-server", EXIT_USAGE)
    if ray is None and render_exe is not None:
        raise fail("--render-exe: only with --ray", EXIT_USAGE)
    with handled(), contextlib.ExitStack() as stack:
        url = settings.server
        runner: Client | BaseRunner
        if ray is not None:
            from ..distributed import RayRunner, TaskOptions, connected

            output.info(stack.enter_context(connected(ray)).describe())
            runner = RayRunner(TaskOptions(cpus=cpus_per_task, render_program=render_exe), log=output.info)
        elif start_server is not None:
            binary = find_server_binary(start_server)
            if binary is None:
                raise fail(f"--start-server {start_server}: not an executable dacrt-server", EXIT_USAGE)
            server = stack.enter_context(LocalServer(binary, extra_args=["--workers", "1"]))
            url = server.url
            output.info(f"started {binary} at {url}")
        if ray is None:
            runner = stack.enter_context(Client(url, token=settings.token, timeout=settings.timeout))
        result = run_compare(
            runner, scene_set, chosen, report, repeat=repeat, baseline=old, metric=time_metric, plots=plots,
            gates=GateSettings(identical=gate_identical, counter_tolerance=counter_tolerance, min_speedup=min_speedup),
            log=output.info,
        )  # fmt: skip
    if output.json:
        output.data(result)
    for gate in result["gates"]:
        if gate["status"] != "passed":
            where = f" {gate['scene']}" if gate["scene"] else ""
            output.info(f"gate {gate['name']}{where}: {gate['status']}: {gate['detail']}")
    output.info(f"report: {report / 'report.md'} ({'passed' if result['passed'] else 'a gate FAILED'})")
    if not result["passed"]:
        raise typer.Exit(EXIT_GATE)
