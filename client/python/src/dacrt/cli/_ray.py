"""`dacrt render --ray`: the render's sample ranges as Ray tasks, one progress bar over all samples, and the
same files a render on the server writes; with --frames, one task per frame."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer
from tqdm import tqdm

from ..models import RenderJob
from ._output import EXIT_INTERRUPTED, Output, handled

#: The options `dacrt render` and `dacrt compare` share for Ray.
RayAddress = Annotated[
    str | None,
    typer.Option("--ray", help="Run on Ray instead of a server: auto (this machine's cluster, else a local one) or a "
                 "cluster's address."),
]  # fmt: skip
RenderExe = Annotated[
    str | None, typer.Option(help="With --ray: the dacrt-render every node runs (default: its own, or PATH's).")
]
CpusPerTask = Annotated[
    float, typer.Option(min=0.01, help="With --ray: CPUs Ray reserves for each task (dacrt-render's threads).")
]


def _check_ray_scene(scene: str, server_only: dict[str, Any]) -> None:
    from ..distributed import BUILTIN_SCENES

    for option, value in server_only.items():
        if value:
            raise typer.BadParameter("a render service's option: not with --ray", param_hint=option)
    if not Path(scene).is_file() and scene not in BUILTIN_SCENES:  # before Ray starts
        raise typer.BadParameter(f"{scene}: no such file, and not a built-in scene ({', '.join(BUILTIN_SCENES)})",
                                 param_hint="SCENE")  # fmt: skip


def render_frames_on_ray(
    output: Output,
    scene: str,
    job: RenderJob,
    address: str,
    *,
    out: Path | None,
    stats: Path | None,
    preview: Path | None,
    render_exe: str | None,
    cpus_per_task: float,
    server_only: dict[str, Any],
) -> None:
    """`dacrt render --ray --frames`: one task per frame, a progress bar over frames, each frame's files as
    dacrt-render names them."""
    from ..distributed import PartTiming, TaskOptions, connected, render_frames

    _check_ray_scene(scene, server_only)
    assert job.frames is not None
    target = out if out is not None else Path(f"{Path(scene).stem}.####.exr")
    with handled(), connected(address) as cluster:
        output.info(cluster.describe())
        bar = tqdm(total=len(job.frames.frames), unit="frame", desc="frames", disable=not output.progress,
                   dynamic_ncols=True)  # fmt: skip

        def arrived(frame: int, part: PartTiming) -> None:
            bar.update(1)

        try:
            with bar:
                done = render_frames(scene, job, job.frames, target, stats=stats, preview=preview,
                                     options=TaskOptions(cpus=cpus_per_task, render_program=render_exe),
                                     on_frame=arrived)  # fmt: skip
        except KeyboardInterrupt:
            output.info("dacrt: interrupted: the sequence's tasks were cancelled")
            raise typer.Exit(EXIT_INTERRUPTED) from None
    files: dict[str, list[str] | str] = {}
    for frame in done.frames:
        for kind, path in done.files[frame].items():
            listed = files.setdefault(kind, [])
            assert isinstance(listed, list)
            listed.append(str(path))
    if done.gif is not None:
        files["preview"] = str(done.gif)
    if output.json:
        output.data({"frames": done.frames, "files": files, "wall_seconds": done.wall_seconds,
                     "nodes": sorted({p.node.hostname for p in done.parts.values()})})  # fmt: skip
        return
    nodes = sorted({part.node.hostname for part in done.parts.values()})
    output.info(f"rendered {done.scene}: {len(done.frames)} frames as {len(done.parts)} tasks on {len(nodes)} "
                f"node(s) ({', '.join(nodes)}) in {done.wall_seconds:.1f} s")  # fmt: skip
    for kind, paths in files.items():
        typer.echo(f"{kind}: {paths if isinstance(paths, str) else ', '.join(paths)}")


def render_on_ray(
    output: Output,
    scene: str,
    job: RenderJob,
    address: str,
    *,
    tasks: int | None,
    out: Path | None,
    stats: Path | None,
    preview: Path | None,
    render_exe: str | None,
    cpus_per_task: float,
    server_only: dict[str, Any],
) -> None:
    from ..distributed import DEFAULT_SPP, PartTiming, TaskOptions, connected, render

    _check_ray_scene(scene, server_only)
    target = out if out is not None else Path(f"{Path(scene).stem}.exr")
    with handled(), connected(address) as cluster:
        output.info(cluster.describe())
        total = job.spp if job.spp is not None else DEFAULT_SPP
        bar = tqdm(total=total, unit="spp", desc="render", disable=not output.progress, dynamic_ncols=True)

        def arrived(part: PartTiming) -> None:
            bar.update(part.samples)

        try:
            with bar:
                done = render(scene, job, target, tasks=tasks, stats=stats, preview=preview,
                              options=TaskOptions(cpus=cpus_per_task, render_program=render_exe),
                              on_part=arrived)  # fmt: skip
        except KeyboardInterrupt:
            output.info("dacrt: interrupted: the render's tasks were cancelled")
            raise typer.Exit(EXIT_INTERRUPTED) from None
    for warning in done.statistics.get("warnings", []):
        output.info(f"warning: {warning}")
    if output.json:
        output.data({"render": done.to_json_dict(), "files": {k: str(v) for k, v in done.files.items()}})
        return
    nodes = ", ".join(node.hostname for node in done.nodes)
    output.info(f"rendered {done.scene}: {done.spp} spp in {len(done.parts)} tasks on {len(done.nodes)} node(s) "
                f"({nodes}) in {done.wall_seconds:.1f} s, merged in {done.merge_seconds:.2f} s")  # fmt: skip
    for kind, path in done.files.items():
        typer.echo(f"{kind}: {path}")
