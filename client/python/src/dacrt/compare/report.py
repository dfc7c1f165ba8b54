"""report.md and the plots: pure functions of report.json."""

from __future__ import annotations

from pathlib import Path
from typing import Any

PLOTS = ("time_per_method", "speedup", "accuracy")


def _ms(value: float) -> str:
    return f"{value:.2f}" if value < 100 else f"{value:.0f}"


def _int(value: int) -> str:
    return f"{value:,}"


def render_markdown(report: dict[str, Any], plots: list[str] | None = None) -> str:
    metric = report["time_metric"]
    lines = ["# dacrt compare", ""]
    machine = report.get("machine", {})
    commit = report.get("commit") or "unknown"
    lines += [
        f"{report['created_at']} · commit `{commit[:12]}` · {machine.get('cpu', '?')} ({machine.get('cpus', '?')} "
        f"CPUs) · methods {', '.join(report['methods'])} · {report['repeat']} repeat(s), medians · time: "
        f"`{metric}` of each job",
        "",
        "Ratios are between methods of this run only (absolute times on a shared machine are noise). Speed-up: the "
        "other method's time / ours (above 1: ours is faster).",
        "",
    ]
    gates = report.get("gates", [])
    if gates:
        verdict = "**passed**" if report.get("passed", True) else "**failed**"
        lines += [f"## Gates: {verdict}", "", "| gate | scene | status | detail |", "|---|---|---|---|"]
        for gate in gates:
            mark = {"passed": "✅", "failed": "❌", "inconclusive": "❔", "skipped": "➖"}.get(gate["status"], "")
            lines.append(f"| {gate['name']} | {gate['scene'] or '—'} | {mark} {gate['status']} | {gate['detail']} |")
        lines.append("")
    for scene in report["scenes"]:
        lines += [f"## {scene['name']}", "", f"`{scene['scene']}` · {scene['settings']}", ""]
        lines += [f"| method | {metric} | render_ms | speed-up of ours | ray/box tests | ray/triangle tests | rays | "
                  "rays/s | image |", "|---|---:|---:|---:|---:|---:|---:|---:|---|"]  # fmt: skip
        for method, summary in scene["summary"].items():
            spread = f" ({_ms(summary['min_ms'])}–{_ms(summary['max_ms'])})" if report["repeat"] > 1 else ""
            speedup = scene["speedups"].get(method)
            ratio = f"{speedup['speedup']:.3f}×" if speedup else ("—" if method == "ours" else "")
            c = summary["counters"]
            lines.append(
                f"| {method} | {_ms(summary['median_ms'])}{spread} | {_ms(summary['median_render_ms'])} | {ratio} | "
                f"{_int(c['ray_box_tests'])} | {_int(c['ray_triangle_tests'])} | {_int(c['rays'])} | "
                f"{summary['rays_per_second']:.3g} | `{summary['image_checksum'][7:19]}` |"
            )
        agreement = scene["agreement"]
        notes = []
        if "afra_ours_identical" in agreement:
            notes.append("afra and ours bit-identical: " + ("yes" if agreement["afra_ours_identical"] else "**no**"))
        if "embree_rmse" in agreement:
            notes.append(f"embree RMSE against {agreement['embree_rmse_against']}: {agreement['embree_rmse']:.4g}")
        for name, s in scene["speedups"].items():
            notes.append(f"ours/{name} time ratio {s['time_ratio']:.3f}")
        if notes:
            lines += ["", "; ".join(notes) + "."]
        accuracy = scene.get("accuracy")
        if accuracy:
            lines += ["", f"Accuracy vs time (reference: {accuracy['reference_method']} at "
                      f"{accuracy['reference_spp']} spp):", "",
                      f"| method | spp | {metric} | RMSE | relMSE |", "|---|---:|---:|---:|---:|"]  # fmt: skip
            for method, points in accuracy["series"].items():
                for p in points:
                    lines.append(f"| {method} | {p['spp']} | {_ms(p['time_ms'])} | {p['rmse']:.4g} | "
                                 f"{p['rel_mse']:.4g} |")  # fmt: skip
        lines.append("")
    if report.get("skipped"):
        lines += ["## Skipped", ""] + [f"- {s['name']}: {s['reason']}" for s in report["skipped"]] + [""]
    if plots:
        lines += ["## Plots", ""] + [f"![{p}]({p}.svg)" for p in plots] + [""]
    return "\n".join(lines)


def write_plots(report: dict[str, Any], folder: Path) -> list[str]:
    """time_per_method, speedup and (where a scene has a reference) accuracy, each as .png and .svg."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    matplotlib.rcParams["svg.hashsalt"] = "dacrt"  # the same report gives the same SVG
    metric = report["time_metric"]
    scenes = report["scenes"]
    methods = report["methods"]
    written: list[str] = []
    if not scenes:
        return written

    def save(figure: Any, name: str) -> None:
        figure.tight_layout()
        for suffix in ("png", "svg"):
            figure.savefig(folder / f"{name}.{suffix}", dpi=120, metadata={"Date": None} if suffix == "svg" else None)
        plt.close(figure)
        written.append(name)

    # Time per method per scene (median, the bar's whiskers the repeats' range).
    figure, axes = plt.subplots(figsize=(max(5.0, 1.6 * len(scenes) * len(methods) / 2), 3.6))
    width = 0.8 / max(1, len(methods))
    for index, method in enumerate(methods):
        xs = [s + (index - (len(methods) - 1) / 2) * width for s in range(len(scenes))]
        medians = [sc["summary"][method]["median_ms"] for sc in scenes]
        low = [m - sc["summary"][method]["min_ms"] for m, sc in zip(medians, scenes, strict=True)]
        high = [sc["summary"][method]["max_ms"] - m for m, sc in zip(medians, scenes, strict=True)]
        axes.bar(xs, medians, width, yerr=[low, high], label=method, capsize=2)
    axes.set_xticks(range(len(scenes)), [sc["name"] for sc in scenes])
    axes.set_ylabel(f"{metric} (median)")
    axes.set_title("Time per method")
    axes.legend()
    save(figure, "time_per_method")

    # Speed-up of ours per scene against each other method.
    others = [m for m in methods if m != "ours"]
    if "ours" in methods and others:
        figure, axes = plt.subplots(figsize=(max(5.0, 1.4 * len(scenes)), 3.6))
        width = 0.8 / len(others)
        for index, other in enumerate(others):
            xs = [s + (index - (len(others) - 1) / 2) * width for s in range(len(scenes))]
            axes.bar(xs, [sc["speedups"][other]["speedup"] for sc in scenes], width, label=f"{other} / ours")
        axes.axhline(1.0, color="black", linewidth=0.8)
        axes.set_xticks(range(len(scenes)), [sc["name"] for sc in scenes])
        axes.set_ylabel("speed-up of ours (× faster)")
        axes.set_title("Speed-up per scene")
        axes.legend()
        save(figure, "speedup")

    # Accuracy vs time: error against the reference by render time, per method, log-log.
    with_reference = [sc for sc in scenes if sc.get("accuracy")]
    if with_reference:
        figure, grid = plt.subplots(2, len(with_reference), figsize=(4.2 * len(with_reference), 6.4), squeeze=False)
        for column, scene in enumerate(with_reference):
            for method, points in scene["accuracy"]["series"].items():
                times = [p["time_ms"] for p in points]
                for row, key in enumerate(("rmse", "rel_mse")):
                    ax = grid[row][column]
                    ax.loglog(times, [max(p[key], 1e-12) for p in points], marker="o", label=method)
                    for p in points:
                        ax.annotate(str(p["spp"]), (p["time_ms"], max(p[key], 1e-12)), fontsize=7,
                                    xytext=(3, 3), textcoords="offset points")  # fmt: skip
            grid[0][column].set_title(f"{scene['name']}: error vs time")
            grid[0][column].set_ylabel("RMSE")
            grid[1][column].set_ylabel("relMSE")
            grid[1][column].set_xlabel(f"{metric} (labels: spp)")
            grid[0][column].legend()
        save(figure, "accuracy")
    return written
