#!/usr/bin/env python3
"""Post-processing of a run directory: plots of every monitored time series (*monitors.csv),
of coupling iterations per window (progress.jsonl), of errors against mesh size for refinement
studies, and one results.xdmf that opens every participant's fields together in ParaView.

  run_post.py RUN_DIR        writes RUN_DIR/plots/*.png and RUN_DIR/results.xdmf
"""
import csv
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None, None
    head, data = rows[0], [[float(v) for v in r] for r in rows[1:] if r]
    return head, list(zip(*data))


def plot_series(run, written):
    for path in sorted(glob.glob(os.path.join(run, "*monitors.csv"))):
        prefix = os.path.basename(path)[: -len("monitors.csv")]
        head, cols = read_csv(path)
        if head is None or len(cols[0]) < 3:
            continue  # a single static step has nothing to plot over time
        t = cols[0]
        for name, values in zip(head[1:], cols[1:]):
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot(t, values, lw=1.5)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(name)
            ax.set_title(f"{prefix}{name}")
            ax.grid(alpha=0.3)
            out = os.path.join(run, "plots", f"{prefix}{name}.png")
            fig.tight_layout()
            fig.savefig(out, dpi=110)
            plt.close(fig)
            written.append(out)


def plot_convergence(run, written):
    summary_path = os.path.join(run, "summary.json")
    if not os.path.exists(summary_path):
        return
    metrics = json.load(open(summary_path)).get("metrics", {})
    levels = sorted(int(k.split("_")[-1]) for k in metrics if k.startswith("l2_error_"))
    if len(levels) < 2:
        return
    h = [1.0 / n for n in levels]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for norm, order in (("l2", 2), ("h1", 1)):
        e = [metrics.get(f"{norm}_error_{n}") for n in levels]
        if None in e:
            continue
        ax.loglog(h, e, "o-", label=f"{norm.upper()} error")
        ax.loglog(h, [e[-1] * (x / h[-1]) ** order for x in h], "k--", lw=0.8,
                  label=f"slope {order}")
    ax.set_xlabel("h (relative)")
    ax.set_ylabel("error")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    out = os.path.join(run, "plots", "convergence.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


def plot_coupling(run, written):
    path = os.path.join(run, "progress.jsonl")
    if not os.path.exists(path):
        return
    windows = []
    for line in open(path):
        try:
            j = json.loads(line)
        except ValueError:
            continue
        if j.get("kind") == "window":
            windows.append(j)
    if not windows:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot([w["t"] for w in windows], [w["iteration"] for w in windows], "o-", ms=3, lw=1)
    ax.set_xlabel("t [s] (end of window)")
    ax.set_ylabel("coupling iterations")
    ax.set_title(f"coupling iterations per window (mean "
                 f"{sum(w['iteration'] for w in windows) / len(windows):.2f})")
    ax.grid(alpha=0.3)
    out = os.path.join(run, "plots", "coupling_iterations.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


def combine_xdmf(run, written):
    """results.xdmf: every participant's temporal collection in one domain."""
    parts = sorted(glob.glob(os.path.join(run, "results", "*.xdmf")))
    if not parts:
        return
    root = ET.Element("Xdmf", Version="3.0")
    domain = ET.SubElement(root, "Domain")
    for p in parts:
        grid = ET.parse(p).getroot().find("Domain/Grid")
        if grid is None:
            continue
        for item in grid.iter("DataItem"):
            if item.get("Format") == "HDF" and item.text and not item.text.startswith("results/"):
                item.text = "results/" + item.text.strip()
        domain.append(grid)
    out = os.path.join(run, "results.xdmf")
    ET.ElementTree(root).write(out, xml_declaration=True, encoding="utf-8")
    written.append(out)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    run = sys.argv[1]
    os.makedirs(os.path.join(run, "plots"), exist_ok=True)
    written = []
    plot_series(run, written)
    plot_convergence(run, written)
    plot_coupling(run, written)
    combine_xdmf(run, written)
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
