#!/usr/bin/python3
"""Plots from the CSV files that `vesalius-bench` writes.

Usage:
    /usr/bin/python3 scripts/bench/plots.py docs/benchmarks          # reads and writes there
    /usr/bin/python3 scripts/bench/plots.py CSV_DIR --out-dir PNG_DIR

Each input is optional; a missing CSV is skipped with a message:

    accuracy.csv          data,knob,value,ms_median,delta_e_mean,delta_e_p99,psnr_db,is_default[,spatial_delta_e_mean]
                          -> accuracy-<data>.png (error against time, Pareto front, defaults marked)
    scaling_viewport.csv  data,pixels,ms_median            -> scaling-viewport.png (log-log, exponent)
    scaling_voxels.csv    voxel_mm,voxels,ms_median        -> scaling-voxels.png (log-log, exponent)
    labels_layout.csv     labels,ms_median                 -> labels-layout.png
    load.csv              voxel_mm,voxels,load_ms,peak_rss_mb -> load.png (two panels)
    thesis_tables.csv     data,configuration,ms_median,ratio_to_ftb,thesis_ratio -> thesis-ratios.png
    scene_aware.csv       data,configuration,ms_median     -> scene-aware.png

The fitted exponents (least squares on the logarithms: ms ~ x^k) go to exponents.csv
(what,exponent) and are printed. Needs numpy and matplotlib (scripts/bench/requirements.sh);
renders with the Agg backend, no display.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
from collections import OrderedDict
from pathlib import Path

DEBIAN_PYTHON = "/usr/bin/python3"


def ensure_modules() -> None:
    """Re-run under Debian's /usr/bin/python3 when this interpreter lacks numpy or matplotlib."""
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        return
    except ImportError as e:
        missing = e.name
    if (os.path.exists(DEBIAN_PYTHON) and os.path.realpath(sys.executable) != os.path.realpath(DEBIAN_PYTHON)
            and not os.environ.get("VES_BENCH_REEXEC")):
        os.environ["VES_BENCH_REEXEC"] = "1"
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON, os.path.abspath(__file__), *sys.argv[1:]])
    print(f"plots: error: the Python module '{missing}' is missing for {sys.executable}; run "
          f"scripts/bench/requirements.sh (apt-get python3-matplotlib python3-numpy) and use {DEBIAN_PYTHON}",
          file=sys.stderr)
    sys.exit(2)


class CsvError(Exception):
    """A CSV that exists but cannot be used (missing columns, bad numbers)."""


def read_csv(path: Path, columns: list[str], numeric: list[str]) -> list[dict]:
    """Reads a header-row CSV; checks the columns; converts `numeric` columns to float (empty -> nan)."""
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        header = [h.strip() for h in (reader.fieldnames or [])]
        missing = [c for c in columns if c not in header]
        if missing:
            raise CsvError(f"{path}: missing column(s) {', '.join(missing)}; expected {','.join(columns)} "
                           f"(found {','.join(header) or 'no header'})")
        rows = []
        for line_no, raw in enumerate(reader, start=2):
            row = {k.strip(): (v or "").strip() for k, v in raw.items() if k is not None}
            if not any(row.values()):
                continue
            for c in numeric:
                text = row.get(c, "")
                try:
                    row[c] = float(text) if text not in ("", "nan", "NaN", "-") else math.nan
                except ValueError:
                    raise CsvError(f"{path}:{line_no}: column {c} holds '{text}', not a number "
                                   "(use '.' as the decimal separator)") from None
            rows.append(row)
    if not rows:
        raise CsvError(f"{path}: no data rows")
    return rows


def fit_exponent(x, y) -> tuple[float, float]:
    """Least-squares fit of log(y) = k log(x) + c over the positive pairs; returns (k, c).

    Units cancel in k (ms per frame against pixels or voxels); nan when fewer than 2 points."""
    import numpy as np
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0) & np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2 or np.unique(x[ok]).size < 2:
        return math.nan, math.nan
    k, c = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)
    return float(k), float(c)


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the non-dominated points for minimal (time ms, error): sorted by time, each one
    has a strictly smaller error than every faster point."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def is_dominated(i: int, points: list[tuple[float, float]]) -> bool:
    """True when another point is no slower and no worse, and better in one of the two."""
    t, e = points[i]
    return any(j != i and pt <= t and pe <= e and (pt < t or pe < e) for j, (pt, pe) in enumerate(points))


def new_figure(width_in: float = 6.4, height_in: float = 4.4, ncols: int = 1):
    """A matplotlib figure (Agg) with ncols panels."""
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, ncols, figsize=(width_in, height_in))
    return fig, axes


def save(fig, path: Path) -> None:
    """Saves a figure at 120 dpi and closes it."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def plot_accuracy(src: Path, out: Path, exponents: list) -> None:
    """accuracy.csv: per data set and metric (mean CIE76 delta-E, and the same after a 1-pixel blur
    when the column exists), the error against ms/frame with the Pareto front as a step line."""
    plot_accuracy_metric(src, out, "delta_e_mean", "mean ΔE (CIE76) against the reference", "")
    with open(src, newline="") as f:
        header = next(csv.reader(f), [])
    if "spatial_delta_e_mean" in header:
        plot_accuracy_metric(src, out, "spatial_delta_e_mean",
                             "mean ΔE after a 1-pixel blur (as seen at a normal distance)", "-spatial")


def plot_accuracy_metric(src: Path, out: Path, metric: str, ylabel: str, suffix: str) -> None:
    """One accuracy plot per data set for the error column `metric`; prints whether the default
    settings lie on the Pareto front (nothing both faster and more accurate)."""
    rows = read_csv(src, ["data", "knob", "value", "ms_median", metric, "is_default"], ["ms_median", metric, "is_default"])
    by_data: OrderedDict[str, list[dict]] = OrderedDict()
    for r in rows:
        if math.isfinite(r["ms_median"]) and math.isfinite(r[metric]):
            by_data.setdefault(r["data"], []).append(r)
    for data, rs in by_data.items():
        # The default rows of every knob are one configuration measured several times: one point,
        # at the median of their times (otherwise measurement noise lets it "dominate" itself).
        default_ms = sorted(r["ms_median"] for r in rs if r["is_default"] == 1)
        if default_ms:
            for r in rs:
                if r["is_default"] == 1:
                    r["ms_median"] = default_ms[len(default_ms) // 2]
        pts = [(r["ms_median"], r[metric]) for r in rs]
        front = pareto_front(pts)
        fig, ax = new_figure(7.2, 5.0)
        knobs = list(OrderedDict.fromkeys(r["knob"] for r in rs))
        import matplotlib.pyplot as plt
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for k, knob in enumerate(knobs):
            sel = [i for i, r in enumerate(rs) if r["knob"] == knob and r["is_default"] != 1]
            ax.scatter([pts[i][0] for i in sel], [pts[i][1] for i in sel], s=22, color=colours[k % len(colours)],
                       label=knob, zorder=3)
        defaults = [i for i, r in enumerate(rs) if r["is_default"] == 1]
        if defaults:
            ax.scatter([pts[i][0] for i in defaults], [pts[i][1] for i in defaults], s=150, marker="*",
                       facecolor="gold", edgecolor="black", linewidth=0.8, label="default settings", zorder=4)
        fx = [pts[i][0] for i in front]
        fy = [pts[i][1] for i in front]
        ax.step(fx, fy, where="post", color="black", linewidth=1.0, alpha=0.7, label="Pareto front", zorder=2)
        labels_at: OrderedDict[tuple, list[str]] = OrderedDict()  # coincident points share one label
        for i, r in enumerate(rs):
            labels_at.setdefault(pts[i], []).append(f"{r['knob']}={r['value']}")
        for p, names in labels_at.items():
            ax.annotate("\n".join(names), p, textcoords="offset points", xytext=(4, 3), fontsize=6)
        ys = [p[1] for p in pts]
        if min(ys) > 0 and max(ys) / min(ys) > 20:
            ax.set_yscale("log")
        ax.set_xlabel("ms per frame (median)")
        ax.set_ylabel(ylabel)
        ax.set_title(f"Accuracy against time: {data}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, out / f"accuracy-{data}{suffix}.png")
        if not defaults:
            print(f"accuracy {data}: no row with is_default=1")
        seen = set()
        for i in defaults:
            key = (rs[i]["ms_median"], rs[i][metric])
            on = not is_dominated(i, pts)
            label = f"{rs[i]['knob']}={rs[i]['value']}"
            if key in seen:
                continue
            seen.add(key)
            print(f"accuracy {data} [{metric}]: default point {label} ({pts[i][0]:.2f} ms, ΔE {pts[i][1]:.3g}) "
                  f"{'lies on' if on else 'does NOT lie on'} the Pareto front")


def plain_log_ticks(ax) -> None:
    """Log-scaled y axis with plain numbers (20, 30, 40) instead of 2 x 10^1."""
    from matplotlib.ticker import FuncFormatter
    fmt = FuncFormatter(lambda v, _: f"{v:g}")
    ax.yaxis.set_major_formatter(fmt)
    ax.yaxis.set_minor_formatter(fmt)
    ax.tick_params(axis="y", which="minor", labelsize=7)


def plot_loglog_series(ax, xs, ys, label: str):
    """Plots one log-log series with its fitted line; returns the exponent."""
    import numpy as np
    k, c = fit_exponent(xs, ys)
    (line,) = ax.plot(xs, ys, "o", label=f"{label} (exponent {k:.2f})" if math.isfinite(k) else label)
    if math.isfinite(k):
        x = np.geomspace(min(v for v in xs if v > 0), max(xs), 50)
        ax.plot(x, np.exp(c) * x ** k, "-", color=line.get_color(), alpha=0.6)
    return k


def plot_scaling_viewport(src: Path, out: Path, exponents: list) -> None:
    """scaling_viewport.csv: ms/frame against pixels per frame, log-log, per data set."""
    rows = read_csv(src, ["data", "pixels", "ms_median"], ["pixels", "ms_median"])
    fig, ax = new_figure()
    for data in OrderedDict.fromkeys(r["data"] for r in rows):
        rs = sorted((r for r in rows if r["data"] == data), key=lambda r: r["pixels"])
        k = plot_loglog_series(ax, [r["pixels"] for r in rs], [r["ms_median"] for r in rs], data)
        exponents.append((f"viewport_{data}", k))
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax)
    ax.set_xlabel("pixels per frame")
    ax.set_ylabel("ms per frame (median)")
    ax.set_title("Frame time against viewport size")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out / "scaling-viewport.png")


def plot_scaling_voxels(src: Path, out: Path, exponents: list) -> None:
    """scaling_voxels.csv: ms/frame against voxel count, log-log (voxel size in mm annotated)."""
    rows = sorted(read_csv(src, ["voxel_mm", "voxels", "ms_median"], ["voxel_mm", "voxels", "ms_median"]),
                  key=lambda r: r["voxels"])
    fig, ax = new_figure()
    k = plot_loglog_series(ax, [r["voxels"] for r in rows], [r["ms_median"] for r in rows], "ms per frame")
    for r in rows:
        ax.annotate(f"{r['voxel_mm']:g} mm", (r["voxels"], r["ms_median"]), textcoords="offset points",
                    xytext=(4, -10), fontsize=7)
    exponents.append(("voxels", k))
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax)
    ax.set_xlabel("voxels")
    ax.set_ylabel("ms per frame (median)")
    ax.set_title("Frame time against volume size")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out / "scaling-voxels.png")


def plot_labels_layout(src: Path, out: Path, exponents: list) -> None:
    """labels_layout.csv: label layout time (ms) against the number of labels."""
    rows = sorted(read_csv(src, ["labels", "ms_median"], ["labels", "ms_median"]), key=lambda r: r["labels"])
    fig, ax = new_figure()
    ax.plot([r["labels"] for r in rows], [r["ms_median"] for r in rows], "o-")
    ax.set_xlabel("labels requested")
    ax.set_ylabel("ms per layout (median)")
    ax.set_ylim(bottom=0)
    ax.set_title("Label layout time")
    ax.grid(True, alpha=0.3)
    save(fig, out / "labels-layout.png")


def plot_load(src: Path, out: Path, exponents: list) -> None:
    """load.csv: load time (ms) and peak resident memory (MB) against voxels, two log-log panels."""
    rows = sorted(read_csv(src, ["voxel_mm", "voxels", "load_ms", "peak_rss_mb"],
                           ["voxel_mm", "voxels", "load_ms", "peak_rss_mb"]), key=lambda r: r["voxels"])
    fig, (a, b) = new_figure(10.0, 4.2, ncols=2)
    x = [r["voxels"] for r in rows]
    for ax, key, ylabel, title in ((a, "load_ms", "load time (ms)", "Load time"),
                                   (b, "peak_rss_mb", "peak RSS (MB)", "Peak memory")):
        ax.plot(x, [r[key] for r in rows], "o-")
        for r in rows:
            ax.annotate(f"{r['voxel_mm']:g} mm", (r["voxels"], r[key]), textcoords="offset points", xytext=(4, -10),
                        fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        plain_log_ticks(ax)
        ax.set_xlabel("voxels")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    save(fig, out / "load.png")


def grouped_panels(rows: list[dict], value_keys: list[tuple[str, str]], ylabel: str, title: str, path: Path,
                   reference_line: float | None = None) -> None:
    """One panel per data set; per configuration one bar per (column, legend label) in value_keys."""
    import numpy as np
    datas = list(OrderedDict.fromkeys(r["data"] for r in rows))
    widths = [max(3.0, 0.9 * len([r for r in rows if r["data"] == d]) * len(value_keys) / 2 + 1.5) for d in datas]
    fig, axes = new_figure(sum(widths), 4.8, ncols=len(datas))
    axes = np.atleast_1d(axes)
    n = len(value_keys)
    for ax, data in zip(axes, datas):
        rs = [r for r in rows if r["data"] == data]
        x = np.arange(len(rs))
        for j, (key, label) in enumerate(value_keys):
            vals = np.array([r[key] for r in rs], float)
            bars = ax.bar(x + (j - (n - 1) / 2) * 0.8 / n, np.nan_to_num(vals), 0.8 / n, label=label)
            for bar, v in zip(bars, vals):
                if math.isfinite(v):
                    ax.annotate(f"{v:.2f}" if v < 10 else f"{v:.0f}", (bar.get_x() + bar.get_width() / 2, v),
                                ha="center", va="bottom", fontsize=6)
                else:
                    ax.annotate("n/a", (bar.get_x() + bar.get_width() / 2, 0), ha="center", va="bottom", fontsize=6)
        if reference_line is not None:
            ax.axhline(reference_line, color="black", linewidth=0.8, alpha=0.6)
        ax.set_xticks(x)
        ax.set_xticklabels([r["configuration"] for r in rs], rotation=35, ha="right", fontsize=7)
        ax.set_title(data)
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y", alpha=0.3)
        if n > 1:
            ax.legend(fontsize=7)
    fig.suptitle(title)
    save(fig, path)


def plot_thesis(src: Path, out: Path, exponents: list) -> None:
    """thesis_tables.csv: ratio of each configuration to front-to-back, ours against the thesis's."""
    rows = read_csv(src, ["data", "configuration", "ms_median", "ratio_to_ftb", "thesis_ratio"],
                    ["ms_median", "ratio_to_ftb", "thesis_ratio"])
    grouped_panels(rows, [("ratio_to_ftb", "ours"), ("thesis_ratio", "thesis")], "time / front-to-back time",
                   "Cost relative to front-to-back: ours and the thesis", out / "thesis-ratios.png", reference_line=1.0)


def plot_scene_aware(src: Path, out: Path, exponents: list) -> None:
    """scene_aware.csv: ms/frame per scene configuration."""
    rows = read_csv(src, ["data", "configuration", "ms_median"], ["ms_median"])
    grouped_panels(rows, [("ms_median", "ms per frame")], "ms per frame (median)", "Scene-aware work",
                   out / "scene-aware.png")


PLOTS = [
    ("accuracy.csv", plot_accuracy),
    ("scaling_viewport.csv", plot_scaling_viewport),
    ("scaling_voxels.csv", plot_scaling_voxels),
    ("labels_layout.csv", plot_labels_layout),
    ("load.csv", plot_load),
    ("thesis_tables.csv", plot_thesis),
    ("scene_aware.csv", plot_scene_aware),
]


def main() -> int:
    ap = argparse.ArgumentParser(description="Plots from vesalius-bench CSV files.",
                                 epilog=__doc__.split("\n\n")[2], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv_dir", type=Path, help="folder with the CSV files (e.g. docs/benchmarks)")
    ap.add_argument("--out-dir", type=Path, help="where the PNGs and exponents.csv go (default: csv_dir)")
    args = ap.parse_args()
    if not args.csv_dir.is_dir():
        print(f"plots: error: {args.csv_dir} is not a folder; give the folder that holds the vesalius-bench CSVs",
              file=sys.stderr)
        return 2
    out = args.out_dir or args.csv_dir
    out.mkdir(parents=True, exist_ok=True)
    import matplotlib
    matplotlib.use("Agg")

    exponents: list[tuple[str, float]] = []
    made, failed = 0, 0
    for name, fn in PLOTS:
        src = args.csv_dir / name
        if not src.exists():
            print(f"skipped {name}: not in {args.csv_dir}")
            continue
        try:
            fn(src, out, exponents)
            made += 1
        except CsvError as e:
            print(f"plots: error: {e}", file=sys.stderr)
            failed += 1
    if exponents:
        with open(out / "exponents.csv", "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["what", "exponent"])
            for what, k in exponents:
                w.writerow([what, f"{k:.4f}" if math.isfinite(k) else "nan"])
        print(f"wrote {out / 'exponents.csv'}")
        for what, k in exponents:
            print(f"exponent {what}: {k:.3f}" if math.isfinite(k) else f"exponent {what}: n/a (fewer than 2 sizes)")
    print(f"plots: {made} made, {failed} failed, {len(PLOTS) - made - failed} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    ensure_modules()
    sys.exit(main())
