#!/usr/bin/env python3
"""Plots of a sweep: a metric against wall time (work-precision) and against the swept parameter.

  plot_sweep.py SWEEP.csv METRIC PARAMETER    writes next to SWEEP.csv
If METRIC is empty, the first metric column is used.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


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
    ax.plot([number(r["wall_s"]) for r in ok], [abs(number(r[metric])) for r in ok], "o-")
    for r in ok:
        ax.annotate(r[param], (number(r["wall_s"]), abs(number(r[metric]))), fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(metric)
    ax.set_title("work-precision")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, f"sweep_{metric}_vs_wall.png"), dpi=110)
    plt.close(fig)
    xs = [number(r[param]) for r in ok]
    if all(x is not None for x in xs):
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(xs, [number(r[metric]) for r in ok], "o-")
        ax.set_xlabel(param)
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(folder, f"sweep_{metric}_vs_parameter.png"), dpi=110)
        plt.close(fig)
    print(f"plots for {metric} in {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
