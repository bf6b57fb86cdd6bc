"""The report's files: ``report.md`` (a table per scene), ``report.csv`` (one row per point)
and the plots (RMSE against steady time, log–log, the Pareto front joined).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .sweep import CSV_COLUMNS, PointResult

if TYPE_CHECKING:  # report.py writes these files: the name only, no import cycle
    from .report import Report


#: The columns of each scene's table in report.md (tests/test_report.py holds docs/report.md to
#: them: a docs table older than the tool fails).
TABLE_COLUMNS = (
    "knob", "value", "backend", "RMSE", "interior RMSE", "edge RMSE", "interior max",
    ">1/255", "FLIP", "steady ms (IQR; min–max)", "first ms", "cold ms", "P", "≈", "note",
)  # fmt: skip


def markdown(report: Report) -> str:
    cfg = report.config
    w, h = cfg.size
    g = cfg.reference_grid
    lines = [
        "# Error against run time",
        "",
        f"Report size {w}x{h}. Reference: numpy float64, spheres/planes at "
        f"{cfg.reference_divisions}× the declared divLatitude and teapots at "
        f"{cfg.reference_divisions}× their divisions, generated textures at "
        f"{cfg.reference_textures:g}× their size, {g}×{g} jittered samples per pixel, each "
        "clamped to [0, 1], box-averaged. Its uncertainty: the RMSE between it and a reference "
        f"refined once more ({cfg.refined_grid}×{cfg.refined_grid} samples, "
        f"{cfg.refined_divisions}× divisions). Errors in display units (1/255 = one level), "
        "every render shown as an 8-bit display shows it (float targets clamped and rounded "
        "like rgba8): over all pixels, over the *interior* (pixels more than two steps from a "
        "silhouette or an edge between objects) and over the *edges*. Steady = median frame "
        "(draw + read back) with its interquartile range and its min–max, the repeats "
        "interleaved across the points; first = fresh renderer to first image in a warm "
        "process; cold = a fresh "
        "process with an empty shader cache (`a4wgpu render`, the baseline). **P** = on the "
        "Pareto front (time × RMSE): no point is both better in RMSE by more than the "
        "reference's uncertainty and faster by more than both interquartile ranges (its "
        "upper quartile below this one's lower); **P·A**, **P·B**, … = tied on the front: "
        "front points within the reference's uncertainty of each other's RMSE (grouped "
        "from the lowest RMSE up), which the reference cannot rank, so between them only "
        "time decides; **≈** = within the reference's uncertainty of the baseline's RMSE. "
        "FLIP = mean NVIDIA FLIP error against the reference (0 = no visible difference).",
        "",
        f"Total {report.seconds:.1f} s. {_adapters_line(report.adapters)}",
    ]
    scenes = list(dict.fromkeys(r.scene for r in report.results))
    header = "| " + " | ".join(TABLE_COLUMNS) + " |"
    rule = (
        "|"
        + "|".join(
            ":-:"
            if c in ("P", "≈")
            else "---"
            if c in ("knob", "value", "backend", "note")
            else "---:"
            for c in TABLE_COLUMNS
        )
        + "|"
    )
    for scene in scenes:
        rows = [r for r in report.results if r.scene == scene]
        ref = report.references.get(scene)
        lines += ["", f"## {scene}", ""]
        if ref is not None:
            exact = f"; exact as declared: {', '.join(ref.exact)}" if ref.exact else ""
            lines += [f"Reference uncertainty: RMSE {_fmt(ref.uncertainty * 255, '.3f', '/255')}"
                      f", interior {_fmt(ref.interior_uncertainty * 255, '.3f', '/255')}"
                      f"{exact}.", ""]  # fmt: skip
        lines += [header, rule]
        for r in rows:
            spread = (f"{_fmt(r.steady_s * 1e3, '.2f')} ({_fmt(r.steady_q1_s * 1e3, '.2f')}–"
                      f"{_fmt(r.steady_q3_s * 1e3, '.2f')}; {_fmt(r.steady_min_s * 1e3, '.1f')}–"
                      f"{_fmt(r.steady_max_s * 1e3, '.1f')})")  # fmt: skip
            cells = [
                r.knob, r.value, r.settings.backend, _fmt(r.rmse * 255, ".3f", "/255"),
                _fmt(r.interior_rmse * 255, ".3f", "/255"), _fmt(r.edge_rmse * 255, ".3f", "/255"),
                _fmt(r.interior_max_abs * 255, ".1f", "/255"),
                _fmt(r.share_off * 100, ".2f", " %"), _fmt(r.flip, ".4f"), spread,
                _fmt(r.first_s * 1e3, ".0f"), _fmt(r.cold_s * 1e3, ".0f"),
                _front_mark(r), "≈" if r.indistinguishable else "", r.note,
            ]  # fmt: skip
            lines.append("| " + " | ".join(cells) + " |")
        names = list(dict.fromkeys(n for r in rows for n in r.objects))
        if names:
            lines += ["", "Interior RMSE per object (1/255; P = on that object's front, the "
                      "rule above with the reference's interior uncertainty on the object):",
                      ""]  # fmt: skip
            lines.append("| knob | value | " + " | ".join(names) + " |")
            lines.append("|---|---|" + "---:|" * len(names))
            for r in rows:
                cells = [_fmt(r.objects.get(n, float("nan")) * 255, ".3f")
                         + (" P" if n in r.object_fronts else "") for n in names]  # fmt: skip
                lines.append(f"| {r.knob} | {r.value} | " + " | ".join(cells) + " |")
            best = report.objects.get(scene, {})
            if best:
                lines += [""] + [f"- **{n}**: {best[n]}" for n in names if n in best]
    return "\n".join(lines) + "\n"


def _adapters_line(adapters: dict[str, str]) -> str:
    """Which adapter the GPU points ran on, and the ``adapter`` knob's others."""
    if not adapters:
        return ""
    (first, device), *others = adapters.items()
    line = f"GPU points on the adapter {first} = {device}"
    if others:
        line += "; the adapter knob: " + ", ".join(f"{a} = {d}" for a, d in others)
    return line + "."


def _front_mark(r: PointResult) -> str:
    if not r.pareto:
        return ""
    return f"P·{r.tie}" if r.tie else "P"


def _fmt(x: float, spec: str, unit: str = "") -> str:
    return "–" if not np.isfinite(x) else f"{x:{spec}}{unit}"


def csv_text(results: Sequence[PointResult]) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in results:
        writer.writerow(r.row())
    return buf.getvalue()


KNOB_COLORS = {
    "baseline": "black", "divisions": "tab:blue", "size": "tab:orange", "texture": "tab:green",
    "format": "tab:red", "msaa": "tab:purple", "backend": "tab:brown", "lod": "tab:pink",
    "filtering": "tab:olive", "msaa×lod": "tab:cyan", "adapter": "tab:gray",
}  # fmt: skip


def plain_number(value: float, _pos: object = None) -> str:
    """A log axis's tick label as a plain number (2, 30, 0.5), never 2×10⁰."""
    return f"{value:g}"


def _two_and_five(value: float, _pos: object = None) -> str:
    mantissa = round(value / 10 ** np.floor(np.log10(value)), 6)
    return plain_number(value) if mantissa in (2.0, 5.0) else ""


def plain_log_axes(ax: Any) -> None:
    """Log scales on both axes with plain tick labels; minor ticks labelled only where the
    axis spans less than two decades, and then only 2 and 5 (else they crowd)."""
    from matplotlib.ticker import FuncFormatter, NullFormatter

    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        axis.set_major_formatter(FuncFormatter(plain_number))
        few = lo > 0 and hi / lo < 100
        axis.set_minor_formatter(FuncFormatter(_two_and_five) if few else NullFormatter())


def plot_figure(scene: str, results: Sequence[PointResult]) -> Any:
    """The matplotlib figure of :func:`plot_png`; raises ImportError without matplotlib or
    adjustText (the ``report`` extra)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from adjustText import adjust_text

    pts = [r for r in results if r.ok and np.isfinite(r.steady_s) and r.rmse > 0]
    fig, (ax, side) = plt.subplots(1, 2, figsize=(10, 5), dpi=110,
                                   gridspec_kw={"width_ratios": (3, 1)})  # fmt: skip
    labelled = []
    for knob, color in KNOB_COLORS.items():
        sel = [r for r in pts if r.knob == knob]
        if not sel:
            continue
        xs = np.array([r.steady_s * 1e3 for r in sel])
        lo = np.array([r.steady_q1_s * 1e3 if np.isfinite(r.steady_q1_s) else x
                       for r, x in zip(sel, xs)])  # fmt: skip
        hi = np.array([r.steady_q3_s * 1e3 if np.isfinite(r.steady_q3_s) else x
                       for r, x in zip(sel, xs)])  # fmt: skip
        ax.errorbar(xs, [r.rmse * 255 for r in sel], xerr=[xs - lo, hi - xs], fmt="none",
                    ecolor=color, elinewidth=0.8, alpha=0.6, zorder=2)  # fmt: skip
        ax.scatter(xs, [r.rmse * 255 for r in sel], c=color, label=knob, s=36, zorder=3)
        labelled += [(r, color) for r in sel]
    front = sorted((r for r in pts if r.pareto), key=lambda r: r.steady_s)
    if front:
        # Circle every front point (ties included); join the staircase of the medians: each
        # front point that has a lower RMSE than every faster one.
        stairs = [r for i, r in enumerate(front) if all(r.rmse < o.rmse for o in front[:i])]
        ax.plot([r.steady_s * 1e3 for r in stairs], [r.rmse * 255 for r in stairs], "k--",
                lw=1, label="Pareto front (circled; ties too)", zorder=2)  # fmt: skip
        ax.scatter([r.steady_s * 1e3 for r in front], [r.rmse * 255 for r in front],
                   facecolors="none", edgecolors="k", s=110, zorder=4)  # fmt: skip
    plain_log_axes(ax)
    ax.set_xlabel("steady frame time (ms, median; bars: interquartile range)")
    ax.set_ylabel("RMSE vs reference (1/255 levels)")
    ax.set_title(f"{scene}: error against run time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    # Points a few percent apart (the formats, 'as declared') cannot carry their names side
    # by side: each gets a number, placed by adjustText, and the names go in a table beside.
    side.axis("off")
    rows = [f"{n:>2}  {r.knob}: {r.value}" for n, (r, _) in enumerate(labelled, 1)]
    side.text(0.0, 1.0, "\n".join(rows), va="top", ha="left", family="monospace", fontsize=8,
              transform=side.transAxes)  # fmt: skip
    fig.tight_layout()
    texts = [ax.text(r.steady_s * 1e3, r.rmse * 255, str(n), fontsize=7, color=color,
                     zorder=5) for n, (r, color) in enumerate(labelled, 1)]  # fmt: skip
    if texts:
        adjust_text(texts, ax=ax, expand=(1.6, 1.8), max_move=None,
                    arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.4"})  # fmt: skip
    return fig


def plot_png(scene: str, results: Sequence[PointResult]) -> bytes | None:
    """RMSE against steady time (log–log) with the Pareto front; None without matplotlib."""
    try:
        fig = plot_figure(scene, results)
    except ImportError:
        return None
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()
