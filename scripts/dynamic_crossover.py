#!/usr/bin/env python3
"""The README's dynamic-scene section from `dacrt-bench --frames ... --json` (bench/dynamic_report_json.h): the
median per-frame time (build + trace) per method and image size with the rays per triangle, the crossover
statements, the machine, and a log-log plot of per-frame time against rays per frame, one line per method.

    dynamic_crossover.py RUN.json [--plot OUT.png] [--plot-link PATH] [--readme README.md] [--command CMD]

Prints the Markdown; with --readme, replaces what lies between the README's `<!-- dynamic-crossover:begin -->`
and `<!-- dynamic-crossover:end -->` lines with it. The plot needs matplotlib (scripts/requirements-bench.txt);
the table is the standard library's.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

BEGIN, END = "<!-- dynamic-crossover:begin -->", "<!-- dynamic-crossover:end -->"
KIND_ORDER = ["primary", "secondary", "diffuse"]


def load(path: str) -> dict:
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    for key in ("machine", "frames", "medians", "crossovers"):
        if key not in doc:
            raise SystemExit(f"dynamic_crossover.py: {path} is not dacrt-bench --frames JSON (no '{key}')")
    return doc


def kinds_of(doc: dict) -> list[str]:
    present = {m["kind"] for m in doc["medians"]}
    return [k for k in KIND_ORDER if k in present] + sorted(present - set(KIND_ORDER))


def methods_of(doc: dict) -> list[str]:
    out: list[str] = []
    for m in doc["medians"]:
        if m["method"] not in out:
            out.append(m["method"])
    return out


def fmt_ms(ms: float) -> str:
    return f"{ms:,.0f}" if ms >= 100 else f"{ms:,.1f}"


def table(doc: dict, kind: str) -> list[str]:
    methods = methods_of(doc)
    rows = [m for m in doc["medians"] if m["kind"] == kind]
    sizes = sorted({m["size"] for m in rows})
    cell = {(m["size"], m["method"]): m for m in rows}
    lines = [
        "| size | rays / frame | rays / triangle | update | " + " | ".join(f"`{m}`" for m in methods) + " |",
        "|---:|---:|---:|---:|" + "---:|" * len(methods),
    ]
    for size in sizes:
        first = cell[(size, methods[0])]
        values = []
        fastest = min(cell[(size, m)]["frame_ms"] for m in methods if (size, m) in cell)
        for m in methods:
            c = cell.get((size, m))
            if c is None:
                values.append("–")
                continue
            text = fmt_ms(c["frame_ms"])
            if c["frame_ms"] == fastest:
                text = f"**{text}**"
            if c["mismatches"]:
                text += f" ({c['mismatches']} mismatches)"
            values.append(text)
        lines.append(f"| {size}² | {first['rays']:,.0f} | {first['rays_per_triangle']:.2f} | "
                     f"{fmt_ms(first['update_ms'])} | " + " | ".join(values) + " |")
    builds = []
    for m in methods:
        c = [r for r in rows if r["method"] == m]
        if c:
            builds.append(f"`{m}` {fmt_ms(c[0]['build_ms'])}")
    lines.append("")
    lines.append(f"Median build per frame, ms: {', '.join(builds)}.")
    return lines


def crossover_lines(doc: dict, kind: str) -> list[str]:
    out = []
    for timing in ("warm", "cold"):
        for c in doc["crossovers"]:
            if c["kind"] == kind and c["timing"] == timing:
                out.append(f"- {timing}, `{c['dacrt']}` against `{c['embree']}`: {c['statement']}")
    return out


def goal_lines(doc: dict, kind: str) -> list[str]:
    """Issue 15's goal, frame by frame: at every size with at most one ray per triangle, how many frames each DACRT
    method's build + warm trace beat the rebuilding Embree's."""
    wins: dict = {}
    for f in doc["frames"]:
        by = {(r["size"], r["method"]): r for r in f.get("results", []) if r["kind"] == kind}
        for (size, method), r in by.items():
            e = by.get((size, "embree"))
            if method in ("embree", "embree-refit", "embree-robust") or e is None or r["rays"] > doc["triangles"]:
                continue
            won, total = wins.get(method, (0, 0))
            wins[method] = (won + (r["build_ms"] + r["trace_ms"] < e["build_ms"] + e["trace_ms"]), total + 1)
    return [f"- `{m}` beat `embree`'s rebuild on {won} of {total} (frame, size) pairs with at most one ray per "
            f"triangle (warm)" for m, (won, total) in wins.items()]


def agreement(doc: dict) -> str:
    bad = doc.get("dacrt_disagreements", 0)
    mism = doc.get("embree_mismatches", 0)
    text = ("The DACRT methods gave identical hits on every frame and ray" if bad == 0
            else f"**{bad} DACRT results disagreed with the reference**")
    text += ("; Embree's (rebuilt and refitted) had no mismatch against them (ties and rounding of t aside)."
             if mism == 0 else f"; **{mism} Embree results had mismatches** (see the run's log).")
    return text


def markdown(doc: dict, plot_link: str | None, commands: list[str]) -> str:
    m = doc["machine"]
    frames = [f["frame"] for f in doc["frames"]]
    lines = [
        f"Measured on {m['cpu_model']} ({m['logical_cpus']} logical CPUs), DACRT kernels `{m['isa_used']}` "
        f"(`--isa {m['isa']}`; Embree picks its own), {doc['threads']} thread(s), {doc['spp']} spp, "
        f"{len(frames)} frames ({', '.join(map(str, frames))}) of animation {doc['animation']} at {doc['fps']:g} fps, "
        f"warm = median of {doc['repeat']} traces after a cold one, medians over frames. "
        f"{doc['scene']}: {doc['triangles']:,} triangles. Times in ms per frame: the method's build (`embree`: a "
        "new BVH; `embree-refit`: a refit, a build on the first frame) plus its trace; `update` (posing the "
        "scene) is the same for every method and not in the method columns. Bold: the fastest.",
        "",
    ]
    for kind in kinds_of(doc):
        lines.append(f"**{kind} rays**")
        lines.append("")
        lines += table(doc, kind)
        lines.append("")
        lines.append("Crossover (rays per frame per triangle below which DACRT's frame is faster):")
        lines.append("")
        lines += crossover_lines(doc, kind)
        lines += goal_lines(doc, kind)
        lines.append("")
    lines.append(agreement(doc))
    lines.append("")
    if plot_link:
        lines.append(f"![per-frame time against rays per frame]({plot_link})")
        lines.append("")
    if commands:
        lines.append("Made by `scripts/dynamic_crossover.sh`:")
        lines.append("")
        lines.append("```")
        lines += commands
        lines.append("```")
    return "\n".join(lines).rstrip() + "\n"


def plot(doc: dict, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kinds = kinds_of(doc)
    from matplotlib.ticker import NullFormatter

    fig, axes = plt.subplots(1, len(kinds), figsize=(6 * len(kinds), 4.6), squeeze=False, sharex=True)
    for ax, kind in zip(axes[0], kinds):
        for method in methods_of(doc):
            rows = sorted((r for r in doc["medians"] if r["kind"] == kind and r["method"] == method),
                          key=lambda r: r["rays"])
            if rows:
                ax.plot([r["rays"] for r in rows], [r["frame_ms"] for r in rows], marker="o", label=method)
        ax.axvline(doc["triangles"], color="grey", linestyle="--", linewidth=1)
        ax.annotate(f"1 ray per triangle\n({doc['triangles']:,} rays)", (doc["triangles"], 0.97),
                    xycoords=("data", "axes fraction"), ha="right", va="top", fontsize=8, color="grey")
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(NullFormatter())  # decades only: the minor labels overlap
        ax.set_xlabel("rays per frame")
        ax.set_ylabel("build + trace per frame, ms (median)")
        ax.set_title(f"{doc['scene']}, {kind} rays")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="lower right")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def replace_section(readme: str, text: str) -> str:
    if BEGIN not in readme or END not in readme:
        raise SystemExit(f"dynamic_crossover.py: the README has no {BEGIN} ... {END} lines")
    head, rest = readme.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return head + BEGIN + "\n" + text + END + tail


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json")
    parser.add_argument("--plot")
    parser.add_argument("--plot-link")
    parser.add_argument("--readme")
    parser.add_argument("--command", action="append", default=[])
    args = parser.parse_args(argv)
    doc = load(args.json)
    if args.plot:
        plot(doc, args.plot)
    text = markdown(doc, args.plot_link or args.plot, args.command)
    if args.readme:
        path = Path(args.readme)
        path.write_text(replace_section(path.read_text(encoding="utf-8"), text), encoding="utf-8")
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
