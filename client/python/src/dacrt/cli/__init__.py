"""The `dacrt` command: render, scenes, jobs, methods and compare, over the library's Client."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import typer

from .. import __version__
from .._client import DEFAULT_TIMEOUT, Client
from .._errors import JobError
from ..models import Camera, Environment, Job, JobState, Radiance, RenderJob
from ._frames import check_patterns, download_frames, frame_range
from ._output import EXIT_INTERRUPTED, Output, fail, handled
from ._ray import CpusPerTask, RayAddress, RenderExe

__all__ = ["app", "main"]

app = typer.Typer(
    name="dacrt",
    help="Render with dacrt-server from the command line: upload scenes, submit and follow jobs, compare methods.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
scenes_app = typer.Typer(help="Uploaded and built-in scenes.", no_args_is_help=True)
jobs_app = typer.Typer(help="Render jobs.", no_args_is_help=True)
app.add_typer(scenes_app, name="scenes")
app.add_typer(jobs_app, name="jobs")


@dataclass
class Settings:
    server: str | None
    token: str | None
    timeout: float
    json: bool

    def client(self) -> Client:
        return Client(self.server, token=self.token, timeout=self.timeout)

    def output(self, json_flag: bool = False) -> Output:
        return Output(json=self.json or json_flag)


JsonFlag = Annotated[bool, typer.Option("--json", help="Machine-readable JSON on stdout.")]


def _settings(ctx: typer.Context) -> Settings:
    settings = ctx.find_root().obj
    if not isinstance(settings, Settings):  # a subcommand's app invoked on its own (tests)
        settings = Settings(None, None, DEFAULT_TIMEOUT, False)
    return settings


def _version(value: bool) -> None:
    if value:
        typer.echo(f"dacrt {__version__}")
        raise typer.Exit()


@app.callback()
def root(
    ctx: typer.Context,
    server: Annotated[
        str | None,
        typer.Option("--server", envvar="DACRT_SERVER", help="The server's URL (default http://127.0.0.1:8080)."),
    ] = None,
    token: Annotated[
        str | None,
        typer.Option("--token", envvar="DACRT_TOKEN", show_default=False, help="Bearer token (never printed)."),
    ] = None,
    timeout: Annotated[float, typer.Option("--timeout", min=0.1, help="Seconds for each request.")] = DEFAULT_TIMEOUT,
    json_output: JsonFlag = False,
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Print the version.")
    ] = False,
) -> None:
    ctx.obj = Settings(server, token, timeout, json_output)


# -- render ----------------------------------------------------------------------------------------------------


def _environment(text: str | None) -> Environment | None:
    if text is None:
        return None
    if text.strip().lower() == "auto":
        return Environment(auto=True)
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise typer.BadParameter(f"{text!r}: give R,G,B, one grey value, or auto", param_hint="--environment") from None
    if len(values) == 1:
        values *= 3
    if len(values) != 3:
        raise typer.BadParameter(f"{text!r}: give R,G,B, one grey value, or auto", param_hint="--environment")
    return Environment(radiance=Radiance(x=values[0], y=values[1], z=values[2]))


def _labels(items: list[str] | None) -> dict[str, str] | None:
    if not items:
        return None
    labels: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise typer.BadParameter(f"{item!r}: give KEY=VALUE", param_hint="--label")
        labels[key] = value
    return labels


def _scene_id(client: Client, scene: str, out: Output) -> str:
    path = Path(scene)
    if path.is_file():
        uploaded = client.upload_scene(path)
        out.info(f"scene {uploaded.name}: {uploaded.id} ({uploaded.triangles} triangles)")
        for warning in uploaded.warnings:
            out.info(f"  warning: {warning}")
        return uploaded.id
    if path.suffix.lower() in (".glb", ".gltf", ".zip", ".tar", ".tgz", ".gz") or "/" in scene:
        raise typer.BadParameter(f"{scene}: no such file", param_hint="SCENE")
    return scene


def _interactive() -> bool:
    return sys.stdin.isatty()


def _follow(client: Client, job: Job, out: Output) -> Job:
    """Waits for the job with a bar; Ctrl-C asks whether to cancel it (or says how, without a terminal)."""
    try:
        return client.wait(job.id, progress=out.progress, raise_on_failure=False)
    except KeyboardInterrupt:
        typer.echo("", err=True)
        if _interactive() and typer.confirm(f"Cancel job {job.id}?", default=True, err=True):
            cancelled = client.cancel(job.id)
            out.info(f"job {job.id}: {cancelled.state.short}")
        else:
            out.info(f"job {job.id} goes on; `dacrt jobs cancel {job.id}` cancels it")
        raise typer.Exit(EXIT_INTERRUPTED) from None


def _describe(job: Job) -> str:
    spec = job.spec
    what = f" ({spec.method}, {spec.width}x{spec.height}, {spec.spp} spp)" if spec is not None else ""
    seconds = f" in {job.timings.render_ms / 1000:.2f} s" if job.timings and job.state is JobState.SUCCEEDED else ""
    return f"job {job.id} {job.state.short}{seconds}{what}"


@app.command()
def render(
    ctx: typer.Context,
    scene: Annotated[str, typer.Argument(help="A scene file (.glb, .gltf, .zip, ...) to upload, or a scene id.")],
    method: Annotated[str | None, typer.Option(help="afra, ours or embree (the server's default: ours).")] = None,
    width: Annotated[int | None, typer.Option(min=1)] = None,
    height: Annotated[int | None, typer.Option(min=1)] = None,
    spp: Annotated[int | None, typer.Option(min=1, help="Samples per pixel.")] = None,
    bounces: Annotated[int | None, typer.Option(min=0)] = None,
    seed: Annotated[int | None, typer.Option(min=0)] = None,
    environment: Annotated[str | None, typer.Option(help="R,G,B radiance, one grey value, or auto.")] = None,
    camera: Annotated[int | None, typer.Option(min=0, help="The scene's camera, by index.")] = None,
    name: Annotated[str | None, typer.Option(help="The job's name.")] = None,
    label: Annotated[list[str] | None, typer.Option(help="KEY=VALUE, repeatable.")] = None,
    priority: Annotated[int | None, typer.Option()] = None,
    idempotency_key: Annotated[str | None, typer.Option(help="The same key returns the same job.")] = None,
    out: Annotated[Path | None, typer.Option("--out", help="Where to write the EXR (default: JOB_ID.exr).")] = None,
    stats: Annotated[Path | None, typer.Option(help="Where to write the statistics JSON.")] = None,
    preview: Annotated[Path | None, typer.Option(help="Where to write the PNG preview.")] = None,
    frames: Annotated[
        str | None,
        typer.Option(help="A-B[:STEP]: frames of the scene's animation, frame n at n / --fps s; each output's "
                     "#### becomes the frame number (a --preview .gif without #### is the animated sequence)."),
    ] = None,
    fps: Annotated[float | None, typer.Option(help="Frames per second of --frames (the server's default: 24).")] = None,
    animation: Annotated[
        str | None, typer.Option(help="Which animation --frames plays: a name or an index (default: the first).")
    ] = None,
    ray: RayAddress = None,
    tasks: Annotated[
        int | None, typer.Option(min=1, help="With --ray: sample ranges, one task each (default: one per CPU).")
    ] = None,
    render_exe: RenderExe = None,
    cpus_per_task: CpusPerTask = 1,
    json_output: JsonFlag = False,
) -> None:
    """Upload SCENE if it is a file, render it, show the progress and download the outputs (with --ray: render it
    on a Ray cluster in sample ranges, merged exactly; with --ray and --frames, one task per frame)."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    if method is not None and method not in ("afra", "ours", "embree"):
        raise typer.BadParameter(f"{method!r}: one of afra, ours, embree", param_hint="--method")
    job_spec = RenderJob(
        scene_id=scene, width=width, height=height, spp=spp, bounces=bounces,
        method=method,
        seed=seed, environment=_environment(environment),
        camera=Camera(index=camera) if camera is not None else None,
        name=name, labels=_labels(label), priority=priority,
        frames=frame_range(frames, fps, animation),
    )  # fmt: skip
    if job_spec.frames is not None:
        check_patterns(job_spec.frames, {"--out": out, "--stats": stats, "--preview": preview})
    if ray is not None:
        from ._ray import render_frames_on_ray, render_on_ray

        server_only = {"--name": name, "--label": label, "--priority": priority, "--idempotency-key": idempotency_key}
        if job_spec.frames is not None:
            # A sequence on Ray: every frame a task of its own (frames need no merge).
            if tasks is not None:
                raise typer.BadParameter("not with --frames (each frame is one task)", param_hint="--tasks")
            render_frames_on_ray(output, scene, job_spec, ray, out=out, stats=stats, preview=preview,
                                 render_exe=render_exe, cpus_per_task=cpus_per_task,
                                 server_only=server_only)  # fmt: skip
            return
        render_on_ray(output, scene, job_spec, ray, tasks=tasks, out=out, stats=stats, preview=preview,
                      render_exe=render_exe, cpus_per_task=cpus_per_task, server_only=server_only)  # fmt: skip
        return
    if tasks is not None or render_exe is not None:
        raise typer.BadParameter("only with --ray", param_hint="--tasks" if tasks is not None else "--render-exe")
    with handled(), settings.client() as client:
        job_spec.scene_id = _scene_id(client, scene, output)
        job = client.submit(job_spec, idempotency_key=idempotency_key)
        output.info(f"job {job.id} {job.state.short}")
        started = time.monotonic()
        job = _follow(client, job, output)
        if job.state is not JobState.SUCCEEDED:
            raise JobError(job)
        if job_spec.frames is not None:
            sequence = download_frames(client, job, out or Path(f"{job.id}.####.exr"), stats, preview)
            if output.json:
                output.data({"job": job, "files": sequence})
            else:
                output.info(f"{_describe(job)}; {len(job.finished_frames)} frames; "
                            f"{time.monotonic() - started:.1f} s waited")  # fmt: skip
                for kind, paths in sequence.items():
                    typer.echo(f"{kind}: {paths if isinstance(paths, str) else ', '.join(paths)}")
            return
        written: dict[str, str] = {}
        target = out if out is not None else Path(f"{job.id}.exr")
        written["image"] = str(client.save_image(job.id, target))
        if stats is not None:
            stats.parent.mkdir(parents=True, exist_ok=True)
            stats.write_bytes(client.statistics_json(job.id))
            written["stats"] = str(stats)
        if preview is not None:
            preview.parent.mkdir(parents=True, exist_ok=True)
            preview.write_bytes(client.preview(job.id))
            written["preview"] = str(preview)
        for warning in job.warnings:
            output.info(f"warning: {warning}")
        if output.json:
            output.data({"job": job, "files": written})
        else:
            output.info(f"{_describe(job)}; {time.monotonic() - started:.1f} s waited")
            for kind, path in written.items():
                typer.echo(f"{kind}: {path}")


# -- scenes ----------------------------------------------------------------------------------------------------


@scenes_app.command("list")
def scenes_list(ctx: typer.Context, json_output: JsonFlag = False) -> None:
    """The server's scenes, the built-in ones first."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        scenes = client.scenes()
    if output.json:
        output.data(scenes)
        return
    output.table(
        ["id", "name", "triangles", "cameras", "lights", "created"],
        [[s.id, s.name + (" (built-in)" if s.builtin else ""), s.triangles, s.cameras, s.lights, s.created_at]
         for s in scenes],
    )  # fmt: skip


@scenes_app.command("upload")
def scenes_upload(
    ctx: typer.Context,
    path: Annotated[Path, typer.Argument(exists=True, dir_okay=False, help="A .glb, .gltf or archive.")],
    name: Annotated[str | None, typer.Option(help="The scene's name.")] = None,
    json_output: JsonFlag = False,
) -> None:
    """Upload a scene: a .glb, a .gltf with the files it names, or a .zip / .tar / .tar.gz of a model folder."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        scene = client.upload_scene(path, name=name)
    if output.json:
        output.data(scene)
        return
    typer.echo(scene.id)
    output.info(f"scene {scene.name}: {scene.triangles} triangles, {scene.size_bytes} bytes")
    for warning in scene.warnings:
        output.info(f"  warning: {warning}")


@scenes_app.command("rm")
def scenes_rm(ctx: typer.Context, ids: Annotated[list[str], typer.Argument(help="Scene ids.")]) -> None:
    """Delete uploaded scenes."""
    settings = _settings(ctx)
    with handled(), settings.client() as client:
        for scene_id in ids:
            client.delete_scene(scene_id)
            settings.output().info(f"deleted scene {scene_id}")


# -- jobs ------------------------------------------------------------------------------------------------------


@jobs_app.command("list")
def jobs_list(
    ctx: typer.Context,
    state: Annotated[
        str | None, typer.Option(help="queued, running, succeeded, failed, cancelled or cancelling.")
    ] = None,
    limit: Annotated[int, typer.Option(min=1, help="At most this many, newest first.")] = 20,
    name: Annotated[str | None, typer.Option(help="Only jobs of this name.")] = None,
    label: Annotated[list[str] | None, typer.Option(help="KEY=VALUE, repeatable.")] = None,
    json_output: JsonFlag = False,
) -> None:
    """Jobs, newest first."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    try:
        parsed = JobState.parse(state) if state is not None else None
    except ValueError as error:
        raise typer.BadParameter(str(error), param_hint="--state") from None
    with handled(), settings.client() as client:
        jobs = client.jobs(parsed, limit, name=name, labels=_labels(label))
    if output.json:
        output.data(jobs)
        return
    rows = []
    for job in jobs:
        spec = job.spec
        rows.append([
            job.id, job.state.short, f"{job.progress.fraction * 100:.0f}%",
            spec.method if spec else "", f"{spec.width}x{spec.height}x{spec.spp}" if spec else "",
            (spec.scene_id[:12] if spec else ""), (spec.name or "") if spec else "", job.created_at,
        ])  # fmt: skip
    output.table(["id", "state", "done", "method", "size", "scene", "name", "created"], rows)


@jobs_app.command("show")
def jobs_show(ctx: typer.Context, job_id: Annotated[str, typer.Argument()], json_output: JsonFlag = False) -> None:
    """One job: its spec, state, progress, history, timings and statistics."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        job = client.job(job_id)
    if output.json:
        output.data(job)
        return
    typer.echo(_describe(job))
    if job.spec is not None:
        typer.echo("spec: " + ", ".join(f"{k}={v}" for k, v in job.spec.to_json_dict().items() if v not in ("", {})))
    progress = job.progress
    eta = f", eta {progress.eta_seconds:.1f} s" if progress.eta_seconds is not None else ""
    typer.echo(f"progress: {progress.fraction * 100:.0f}% {progress.phase} (bounce {progress.bounce}){eta}")
    if job.error:
        typer.echo(f"error: {job.error}")
    for change in job.history:
        typer.echo(f"  {change.at}  {change.state.short:<10}  {change.reason}")
    if job.timings is not None:
        t = job.timings
        typer.echo(f"timings: render {t.render_ms:.1f} ms (build {t.build_ms:.1f}, trace {t.trace_ms:.1f}, "
                   f"shade {t.shade_ms:.1f}), queued {t.queued_ms:.1f} ms, write {t.write_ms:.1f} ms")
    if job.statistics is not None:
        s = job.statistics
        typer.echo(f"statistics: {s.rays} rays, {s.rays_per_second:.3g} rays/s, {s.waves} waves")
    for warning in job.warnings:
        typer.echo(f"warning: {warning}")


@jobs_app.command("watch")
def jobs_watch(ctx: typer.Context, job_id: Annotated[str, typer.Argument()], json_output: JsonFlag = False) -> None:
    """Follow a job to its end (a bar; with --json one Job per line). Exit 1 unless it succeeded."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        if output.json:
            last: Job | None = None
            for update in client.watch(job_id):
                output.line(update)
                last = update
        else:
            last = _follow(client, client.job(job_id), output)
            output.info(_describe(last))
        if last is not None and last.state is not JobState.SUCCEEDED:
            raise JobError(last)


@jobs_app.command("cancel")
def jobs_cancel(ctx: typer.Context, ids: Annotated[list[str], typer.Argument()], json_output: JsonFlag = False) -> None:
    """Cancel queued or running jobs."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        jobs = [client.cancel(job_id) for job_id in ids]
    if output.json:
        output.data(jobs)
        return
    for job in jobs:
        typer.echo(f"{job.id} {job.state.short}")


@jobs_app.command("requeue")
def jobs_requeue(
    ctx: typer.Context, ids: Annotated[list[str], typer.Argument()], json_output: JsonFlag = False
) -> None:
    """Queue failed or cancelled jobs again."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        jobs = [client.requeue(job_id) for job_id in ids]
    if output.json:
        output.data(jobs)
        return
    for job in jobs:
        typer.echo(f"{job.id} {job.state.short}")


@jobs_app.command("rm")
def jobs_rm(ctx: typer.Context, ids: Annotated[list[str], typer.Argument()]) -> None:
    """Remove finished jobs with their files (unfinished ones are refused: cancel them first)."""
    settings = _settings(ctx)
    with handled(), settings.client() as client:
        for job_id in ids:
            state = client.job(job_id).state
            if not state.is_final:
                raise fail(f"job {job_id} is {state.short}: cancel it first (dacrt jobs cancel {job_id})")
            client.delete_job(job_id)
            settings.output().info(f"removed job {job_id}")


# -- methods ---------------------------------------------------------------------------------------------------


@app.command()
def methods(ctx: typer.Context, json_output: JsonFlag = False) -> None:
    """The render methods and every job parameter's default and bounds on this server."""
    settings = _settings(ctx)
    output = settings.output(json_output)
    with handled(), settings.client() as client:
        listed = client.methods()
    if output.json:
        output.data(listed)
        return
    output.table(["method", "description"], [[m.name, m.description] for m in listed])
    if listed:
        typer.echo("")
        output.table(
            ["parameter", "type", "default", "min", "max"],
            [[p.name, p.type, p.default_value, p.minimum, p.maximum] for p in listed[0].parameters],
        )


from . import _compare as _compare  # noqa: E402  (registers `dacrt compare`)


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        sys.exit(EXIT_INTERRUPTED)

