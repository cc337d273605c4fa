#!/usr/bin/env python3
"""Plots of a sweep: a metric against wall time (work-precision) and against the swept parameter.

  plot_sweep.py SWEEP.csv METRIC PARAMETER    writes next to SWEEP.csv
If METRIC is empty, the first metric column is used. Points are joined in order of their
abscissa and labelled with the parameter's value; an axis is logarithmic where its values are
positive and span more than a factor of 10, with ticks at 1, 2 and 5 of each decade.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402


def number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def wide(values):
    return all(v > 0 for v in values) and max(values) > 10 * min(values)


def axis_scale(axis, values, set_scale):
    """Log scale with readable ticks for wide positive ranges, linear otherwise."""
    if not wide(values):
        return
    set_scale("log")
    axis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(ticker.NullFormatter())


def line(ax, pts, xlabel, ylabel, title):
    pts = sorted(pts)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-")
    for x, y, text in pts:
        ax.annotate(text, (x, y), fontsize=8, xytext=(4, 3), textcoords="offset points")
    axis_scale(ax.xaxis, [p[0] for p in pts], ax.set_xscale)
    axis_scale(ax.yaxis, [p[1] for p in pts], ax.set_yscale)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")


def main():
    path, metric, param = sys.argv[1], sys.argv[2], sys.argv[3]
    rows = list(csv.DictReader(open(path)))
    if not rows:
        return 1
    fixed = {param, "status", "wall_s", "coupling_iterations_mean"}
    metrics = [k for k in rows[0] if k not in fixed]
    if not metric:
        metric = next((m for m in metrics if any(number(r[m]) is not None for r in rows)), None)
    if metric is None or metric not in rows[0]:
        print(f"no metric '{metric}' in {path}; metrics: {', '.join(metrics)}")
        return 1
    ok = [r for r in rows if r["status"] == "ok" and number(r[metric]) is not None]
    folder = os.path.dirname(path)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    line(ax, [(number(r["wall_s"]), abs(number(r[metric])), f"{param}={r[param]}") for r in ok], "wall time [s]",
         f"|{metric}|", f"work-precision: {metric} against run time")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"sweep_{metric}_vs_wall.png"), dpi=110)
    plt.close(fig)
    written = [f"sweep_{metric}_vs_wall.png"]
    xs = [number(r[param]) for r in ok]
    if ok and all(x is not None for x in xs):
        fig, ax = plt.subplots(figsize=(6, 4.5))
        line(ax, [(x, number(r[metric]), "") for x, r in zip(xs, ok)], param, metric, f"{metric} against {param}")
        fig.tight_layout()
        fig.savefig(os.path.join(folder, f"sweep_{metric}_vs_parameter.png"), dpi=110)
        plt.close(fig)
        written.append(f"sweep_{metric}_vs_parameter.png")
    print(f"plots for {metric} in {folder}: {', '.join(written)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
