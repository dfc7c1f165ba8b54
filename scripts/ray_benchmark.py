"""The README's Ray measurement (a benchmark, not a test): one render on a local Ray instance (`--ray auto` on a
machine with no cluster) against one dacrt-render process, and what each task costs besides rendering.

    .venv/bin/python scripts/ray_benchmark.py ../shared/scenes/bunny.glb --size 512 --spp 256 --tasks 2,8 \\
        --json out/ray-benchmark.json

Runs, in order: dacrt-render alone with every CPU (--threads 0) and with one thread; then on Ray, for each
--tasks value, the same job cut into that many sample ranges of one CPU each; then a tiny job (the built-in
Cornell box, 32 x 32 x 8 spp, 8 tasks) whose time is nearly all overhead. Every image is checked against the
single process's (the largest relative difference is printed). Per task: scheduling and start (submitted until
the task runs: the first task's, and the median, which includes waiting for a CPU), scene write and process
start, the dacrt-render process outside render() (load, build, write), and the part's trip back to the driver;
per render: ray.put of the scene and the merge."""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

import dacrt
from dacrt import distributed
from dacrt._server import find_program
from dacrt.compare.runner import machine_info


def _single(program: Path, scene: str, args: list[str], threads: int, out: Path) -> float:
    started = time.monotonic()
    subprocess.run([str(program), scene, *args, "--threads", str(threads), "--out", str(out)], check=True,
                   capture_output=True)  # fmt: skip
    return time.monotonic() - started


def _same(a: Path, b: Path) -> float:
    """The largest relative difference over every channel and pixel."""
    x, y = dacrt.read_exr(a), dacrt.read_exr(b)
    worst = 0.0
    for name, channel in y.channels.items():
        ref = channel.astype(np.float64)
        diff = np.abs(x.channels[name].astype(np.float64) - ref)
        worst = max(worst, float(np.max(np.where(ref != 0, diff / np.abs(np.where(ref != 0, ref, 1)), diff))))
    return worst


def _overheads(done: distributed.DistributedRender) -> dict[str, float]:
    def median_ms(values: list[float]) -> float:
        return 1000.0 * statistics.median(values)

    parts = done.parts
    return {
        # The first task to start: scheduling and a worker's start, no queueing behind other tasks.
        "first_start_ms": 1000.0 * min(p.started_at - p.submitted_at for p in parts),
        "scheduling_and_start_ms": median_ms([p.started_at - p.submitted_at for p in parts]),  # queueing included
        "scene_write_and_spawn_ms": median_ms([p.process_started_at - p.started_at for p in parts]),
        "process_outside_render_ms": median_ms(
            [p.process_ended_at - p.process_started_at - p.render_ms / 1000 for p in parts]
        ),
        "result_back_ms": median_ms([p.received_at - p.process_ended_at for p in parts]),
        "render_ms": median_ms([p.render_ms / 1000 for p in parts]),
        "put_ms": 1000.0 * done.put_seconds,
        "merge_ms": 1000.0 * done.merge_seconds,
        "wall_s": done.wall_seconds,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--spp", type=int, default=256)
    parser.add_argument("--tasks", default="2,8")
    parser.add_argument("--environment", default="1,1,1")
    parser.add_argument("--render-exe", default=None)
    parser.add_argument("--json", type=Path, default=None)
    options = parser.parse_args()

    program = find_program("dacrt-render", "cli", "DACRT_RENDER_EXE", options.render_exe)
    if program is None:
        sys.exit("no dacrt-render: build it or set DACRT_RENDER_EXE")
    env = ["--environment", options.environment]
    args = ["--width", str(options.size), "--height", str(options.size), "--spp", str(options.spp), *env]
    r, g, b = (float(v) for v in options.environment.split(","))
    radiance = dacrt.Radiance(x=r, y=g, z=b)
    job = dacrt.RenderJob(scene_id=options.scene, width=options.size, height=options.size, spp=options.spp,
                          environment=dacrt.Environment(radiance=radiance))
    cpus = os.cpu_count() or 1
    result: dict[str, Any] = {"scene": options.scene, "size": options.size, "spp": options.spp, "cpus": cpus,
                              "cpu": machine_info()["cpu"], "python": platform.python_version()}  # fmt: skip
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        result["single_all_threads_s"] = _single(program, options.scene, args, 0, work / "single.exr")
        print(f"one dacrt-render process, {cpus} threads: {result['single_all_threads_s']:.2f} s", flush=True)
        result["single_one_thread_s"] = _single(program, options.scene, args, 1, work / "single1.exr")
        print(f"one dacrt-render process, 1 thread: {result['single_one_thread_s']:.2f} s", flush=True)
        runs = []
        with distributed.connected("auto") as cluster:
            print(cluster.describe(), flush=True)
            task_options = distributed.TaskOptions(render_program=str(program))
            for tasks in [int(t) for t in options.tasks.split(",")]:
                out = work / f"ray-{tasks}.exr"
                done = distributed.render(options.scene, job, out, tasks=tasks, options=task_options)
                worst = _same(out, work / "single.exr")
                run = {"tasks": tasks, **_overheads(done), "max_relative_difference": worst}
                run["speedup_vs_single_all_threads"] = result["single_all_threads_s"] / done.wall_seconds
                run["speedup_vs_single_one_thread"] = result["single_one_thread_s"] / done.wall_seconds
                runs.append(run)
                print(json.dumps(run), flush=True)
            tiny = dacrt.RenderJob(scene_id="cornell", width=32, height=32, spp=8)
            done = distributed.render("cornell", tiny, work / "tiny.exr", tasks=8, options=task_options)
            result["tiny_job_8_tasks"] = _overheads(done)
            print("tiny job:", json.dumps(result["tiny_job_8_tasks"]), flush=True)
        result["ray"] = runs
    if options.json is not None:
        options.json.parent.mkdir(parents=True, exist_ok=True)
        options.json.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
