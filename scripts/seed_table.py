#!/usr/bin/env python3
"""The seed paper's table from dacrt-bench JSON: afra ms / ours ms (speed-up) per scene, ray kind and image size,
warm and cold, with the ablation and a chart of speed-up against image size.

    seed_table.py MAIN.json [MORE.json ...] [--ablation ABL.json] [--embree EMB.json] [--chart OUT.png] [--readme README.md]

Prints the Markdown; with --readme, replaces what lies between the README's `<!-- seed-table:begin -->` and
`<!-- seed-table:end -->` lines with it. The chart needs matplotlib (scripts/seed_table.sh installs it into .venv);
everything else is the standard library, so the table logic is tested without it (tests/scripts/).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections import OrderedDict
from pathlib import Path

BEGIN, END = "<!-- seed-table:begin -->", "<!-- seed-table:end -->"
KIND_ORDER = ["primary", "secondary", "diffuse"]


def load(path: str) -> dict:
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    if "results" not in doc or "machine" not in doc:
        raise SystemExit(f"seed_table.py: {path} is not dacrt-bench JSON (no 'results' or 'machine')")
    return doc


def index(results: list[dict]) -> dict:
    """(scene, kind, size) -> {method: result}."""
    out: dict = OrderedDict()
    for r in results:
        out.setdefault((r["scene"], r["kind"], r["size"]), {})[r["method"]] = r
    return out


# Unit costs of the traversal's three kinds of work on the AVX2 machine the README names, from `dacrt-bench
# --profile` (ns per ray/box test, record swap, ray/triangle test): the counters priced with them give a speed-up
# that repeats exactly from run to run, to read beside the timed one on a noisy machine.
UNIT_NS = {"ray_box_tests": 1.15, "ray_swaps": 12.6, "ray_triangle_tests": 3.4}


def priced_ms(r: dict) -> float:
    """The traversal's exact work counts priced at UNIT_NS, in ms (a model: setup and leaves' overhead left out)."""
    return sum(r.get(key, 0) * ns for key, ns in UNIT_NS.items()) * 1e-6


def priced_ratio(a: dict, o: dict) -> float:
    p = priced_ms(o)
    return priced_ms(a) / p if p > 0 else float("nan")


def fmt_ms(ms: float) -> str:
    return f"{ms:,.0f}" if ms >= 100 else f"{ms:,.1f}"


def ratio(a: dict, b: dict, key: str = "trace_ms") -> float:
    return a[key] / b[key] if b[key] > 0 else float("nan")


def machine_line(doc: dict) -> str:
    m = doc["machine"]
    isa = m.get("isa_used") or m.get("isa", "auto")
    has = "AVX-512" if m.get("cpu_has_avx512f") else ("AVX2, no AVX-512" if m.get("cpu_has_avx2") else "no AVX2")
    return f"{m.get('cpu_model', '?')} ({m.get('logical_cpus', '?')} logical CPUs; {has}), DACRT kernels `{isa}`"


def scenes_in_order(rows: dict) -> list[str]:
    seen: list[str] = []
    for scene, _, _ in rows:
        if scene not in seen:
            seen.append(scene)
    return seen


def seed_table(doc: dict) -> tuple[str, dict]:
    """The main table and the speed-ups by (scene, kind) -> {size: warm speed-up} for the chart."""
    rows = index(doc["results"])
    sizes = sorted({size for _, _, size in rows})
    kinds = [k for k in KIND_ORDER if any(kind == k for _, kind, _ in rows)]
    lines = ["| scene | triangles | kind | " + " | ".join(f"{s}² afra / ours ms (speed-up)" for s in sizes) + " |",
             "|---|---:|---|" + "---:|" * len(sizes)]
    curves: dict = OrderedDict()
    by_size: dict = {s: [] for s in sizes}
    priced_by_size: dict = {s: [] for s in sizes}
    for scene in scenes_in_order(rows):
        for kind in kinds:
            cells, triangles = [], None
            for size in sizes:
                row = rows.get((scene, kind, size), {})
                a, o = row.get("afra"), row.get("ours")
                if not a or not o:
                    cells.append("–")
                    continue
                triangles = a["triangles"]
                s = ratio(a, o)
                curves.setdefault((scene, kind), {})[size] = s
                by_size[size].append(s)
                priced_by_size[size].append((priced_ratio(a, o), scene, kind))
                cells.append(f"{fmt_ms(a['trace_ms'])} / {fmt_ms(o['trace_ms'])} (**{s:.2f}**)")
            if triangles is not None:
                lines.append(f"| {scene} | {triangles:,} | {kind} | " + " | ".join(cells) + " |")
    lines.append("")
    for size in sizes:
        v = by_size[size]
        if v:
            lines.append(f"{size}²: median ours/afra **{statistics.median(v):.2f}**, min {min(v):.2f}, max {max(v):.2f} "
                         f"over {len(v)} rows  ")
    lines.append("")
    units = ", ".join(f"{key.replace('ray_', '').replace('_', ' ')[:-1]} {ns} ns" for key, ns in UNIT_NS.items())
    lines.append(f"The same rows' exact work counts priced at the unit costs of `--profile` ({units}): a speed-up "
                 "that repeats from run to run, where the timed one moves with the machine's load.")
    lines.append("")
    for size in sizes:
        v = priced_by_size[size]
        if v:
            worst = min(v)
            below = sum(1 for p, _, _ in v if p < 1.0)
            lines.append(f"{size}²: priced median ours/afra **{statistics.median(p for p, _, _ in v):.2f}**, "
                         f"min {worst[0]:.2f} ({worst[1]} {worst[2]}), max {max(v)[0]:.2f}, {below} of {len(v)} "
                         "rows below 1.00  ")
    return "\n".join(lines) + "\n", curves


def detail_table(doc: dict) -> str:
    """At the largest size: cold ratios, setup shares, box and triangle tests, swaps."""
    rows = index(doc["results"])
    size = max(size for _, _, size in rows)
    lines = [f"At {size}²: cold (first call on a fresh tracer) against warm (median of the repeats), the share of "
             "each call that is setup (ray records in, hits out: the same work for both methods), and the work counts.",
             "",
             "| scene | kind | rays | cold afra / ours ms (speed-up) | setup % warm / cold (ours) | box tests ours/afra "
             "| triangle tests ours/afra | swaps ours/afra | priced afra/ours |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for (scene, kind, s), row in rows.items():
        a, o = row.get("afra"), row.get("ours")
        if s != size or not a or not o:
            continue
        warm_setup = 100 * o["warm_setup_ms"] / o["trace_ms"] if o["trace_ms"] else float("nan")
        cold_setup = 100 * o["cold_setup_ms"] / o["cold_ms"] if o["cold_ms"] else float("nan")
        lines.append(
            f"| {scene} | {kind} | {o['rays']:,} | {fmt_ms(a['cold_ms'])} / {fmt_ms(o['cold_ms'])} "
            f"({ratio(a, o, 'cold_ms'):.2f}) | {warm_setup:.1f} / {cold_setup:.1f} "
            f"| {100 * o['ray_box_tests'] / max(1, a['ray_box_tests']):.1f} % "
            f"| {100 * o['ray_triangle_tests'] / max(1, a['ray_triangle_tests']):.1f} % "
            f"| {100 * o.get('ray_swaps', 0) / max(1, a.get('ray_swaps', 0)):.1f} % | {priced_ratio(a, o):.2f} |")
    return "\n".join(lines) + "\n"


def ablation_table(doc: dict) -> str:
    rows = index(doc["results"])
    variants = []
    for r in doc["results"]:
        if r["method"] not in ("afra", "ours") and r["method"] not in variants and r["method"] != "embree":
            variants.append(r["method"])
    size = max(size for _, _, size in rows)
    lines = [f"Each variant's warm time relative to its base method (`afra-*` to afra, `ours-*` to ours), {size}²: above "
             "1.00 means what the variant changes helps the default.", "",
             "| scene | kind | afra ms | ours ms (speed-up) | " + " | ".join(f"`{v}`" for v in variants) + " |",
             "|---|---|---:|---:|" + "---:|" * len(variants)]
    medians: dict = {v: [] for v in variants}
    for (scene, kind, s), row in rows.items():
        a, o = row.get("afra"), row.get("ours")
        if s != size or not a or not o:
            continue
        cells = []
        for v in variants:
            r = row.get(v)
            base = a if v.startswith("afra") else o
            if not r:
                cells.append("–")
                continue
            medians[v].append(ratio(r, base))
            cells.append(f"{fmt_ms(r['trace_ms'])} ({ratio(r, base):.2f})")
        lines.append(f"| {scene} | {kind} | {fmt_ms(a['trace_ms'])} | {fmt_ms(o['trace_ms'])} ({ratio(a, o):.2f}) | "
                     + " | ".join(cells) + " |")
    lines.append("| **median** | | | | " + " | ".join(
        f"**{statistics.median(medians[v]):.2f}**" if medians[v] else "–" for v in variants) + " |")
    return "\n".join(lines) + "\n"


def embree_table(doc: dict) -> str:
    rows: dict = OrderedDict()  # (scene, kind, size, threads) -> {method: result}
    for r in doc["results"]:
        rows.setdefault((r["scene"], r["kind"], r["size"], r["threads"]), {})[r["method"]] = r
    lines = ["| scene | size | kind | rays | threads | ours ms | embree build + trace ms | ours / embree | "
             "ours bytes per ray in flight |", "|---|---:|---|---:|---:|---:|---:|---:|---:|"]
    for (scene, kind, size, _), row in rows.items():
        o, e = row.get("ours"), row.get("embree")
        if not o or not e:
            continue
        emb = e["build_ms"] + e["trace_ms"]
        bpr = o.get("bytes_per_ray")
        bpr_text = f"{bpr:.1f}" if bpr is not None else "–"
        lines.append(f"| {scene} | {size}² | {kind} | {o['rays']:,} | {o['threads']} | {fmt_ms(o['trace_ms'])} | "
                     f"{fmt_ms(e['build_ms'])} + {fmt_ms(e['trace_ms'])} | {o['trace_ms'] / emb:.2f} | {bpr_text} |")
    return "\n".join(lines) + "\n"


def chart(curves: dict, machine: str, path: str) -> None:
    import matplotlib  # noqa: PLC0415 (only the chart needs it)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, ax = plt.subplots(figsize=(11, 5.5), dpi=110)
    styles = {"primary": "-", "secondary": "--", "diffuse": ":"}
    scenes = list(OrderedDict.fromkeys(scene for scene, _ in curves))
    colours = plt.get_cmap("tab10")
    for (scene, kind), points in curves.items():
        sizes = sorted(points)
        ax.plot(sizes, [points[s] for s in sizes], styles.get(kind, "-"), marker="o",
                color=colours(scenes.index(scene) % 10), label=f"{scene} {kind}")
    ax.axhline(1.0, color="black", linewidth=0.8)
    by_size: dict = {}
    for points in curves.values():
        for size, v in points.items():
            by_size.setdefault(size, []).append(v)
    # Only sizes measured on every row: a size run on one scene (4096² on Sibenik) is no median of the set.
    full = max(len(v) for v in by_size.values())
    median_sizes = sorted(size for size, v in by_size.items() if len(v) == full)
    ax.plot(median_sizes, [statistics.median(by_size[s]) for s in median_sizes], "-", color="black", linewidth=3,
            marker="s", label="median of all rows", zorder=5)
    ax.set_xscale("log", base=2)
    all_sizes = sorted({s for points in curves.values() for s in points})
    ax.set_xticks(all_sizes, [f"{s}²" for s in all_sizes])
    ax.set_xlabel("image size (4 spp)")
    ax.set_ylabel("speed-up ours / afra (warm)")
    ax.set_title(f"DACRT with ray sampling against Áfra's, one thread\n{machine}", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path)


def splice(readme: Path, text: str) -> None:
    content = readme.read_text(encoding="utf-8")
    if BEGIN not in content or END not in content:
        raise SystemExit(f"seed_table.py: {readme} has no {BEGIN} ... {END} block")
    head, rest = content.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    readme.write_text(head + BEGIN + "\n" + text + END + tail, encoding="utf-8")


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("main_json", nargs="+", help="dacrt-bench JSON of afra and ours (several: their results joined)")
    p.add_argument("--ablation", help="dacrt-bench JSON with the variants (--ablation and recursion variants)")
    p.add_argument("--embree", nargs="+", help="dacrt-bench JSON of ours against Embree (several: joined)")
    p.add_argument("--chart", help="write the speed-up chart to this PNG (needs matplotlib)")
    p.add_argument("--chart-link", help="how the Markdown refers to the chart (default: the --chart path)")
    p.add_argument("--command", action="append", default=[], help="a command line to print with the tables")
    p.add_argument("--readme", help="splice the Markdown into this README")
    args = p.parse_args(argv)

    doc = load(args.main_json[0])
    for extra in args.main_json[1:]:
        doc["results"] += load(extra)["results"]
    machine = machine_line(doc)
    parts = [f"CPU and ISA: {machine}. One thread; warm = the median of `--repeat` calls after a first, cold one; "
             "generated by `scripts/seed_table.sh`.", ""]
    if args.command:
        parts += ["Commands:", "", "```"] + args.command + ["```", ""]
    table, curves = seed_table(doc)
    parts += [table]
    if args.chart:
        chart(curves, machine, args.chart)
        parts += [f"![ours/afra speed-up against image size]({args.chart_link or args.chart})", ""]
    parts += [detail_table(doc)]
    if args.ablation:
        parts += ["#### Ablation", "", ablation_table(load(args.ablation))]
    if args.embree:
        embree = load(args.embree[0])
        for extra in args.embree[1:]:
            embree["results"] += load(extra)["results"]
        parts += ["#### Against Embree (build + trace)", "", embree_table(embree)]
    text = "\n".join(parts)
    if args.readme:
        splice(Path(args.readme), text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
