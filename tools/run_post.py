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
    """Errors against mesh size for every refinement-study metric NAME_error_N (slope 1 for H1
    norms, 2 otherwise)."""
    summary_path = os.path.join(run, "summary.json")
    if not os.path.exists(summary_path):
        return
    metrics = json.load(open(summary_path)).get("metrics", {})
    groups = {}
    for k, v in metrics.items():
        head, _, tail = k.rpartition("_")
        # refinement levels are the ones the study ran (it writes dofs_N for each)
        if head.endswith("error") and tail.isdigit() and f"dofs_{tail}" in metrics \
                and int(tail) > 0 and isinstance(v, (int, float)):
            groups.setdefault(head, {})[int(tail)] = v
    groups = {k: g for k, g in groups.items() if len(g) >= 2}
    if not groups:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    for name in sorted(groups):
        levels = sorted(groups[name])
        h = [1.0 / n for n in levels]
        e = [groups[name][n] for n in levels]
        order = 1 if "h1" in name else 2
        line, = ax.loglog(h, e, "o-", label=name.replace("_error", ""))
        ax.loglog(h, [e[-1] * (x / h[-1]) ** order for x in h], "--", lw=0.7, color=line.get_color())
    ax.set_xlabel("h (relative)")
    ax.set_ylabel("error (dashed: slope 1 for H1, 2 for L2)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    out = os.path.join(run, "plots", "convergence.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


def plot_poro_references(run, written):
    """Comparisons a poro run writes against its reference solution."""
    for path in sorted(glob.glob(os.path.join(run, "*leak_curve.csv"))):
        head, cols = read_csv(path)
        if head is None:
            continue
        c = dict(zip(head, cols))
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        ax.semilogy([s / 1e3 for s in c["solid_stress"]], [q * 1e6 for q in c["leak_rate_1d"]], "k-",
                    label="1D reduction")
        ax.semilogy([s / 1e3 for s in c["solid_stress"]], [q * 1e6 for q in c["leak_rate"]], "o",
                    label="poro_solver")
        ax.set_xlabel("solid stress [kPa]")
        ax.set_ylabel("stationary leak rate [mm^2/s per unit depth]")
        ax.set_title(f"max relative difference {max(c['rel_err']):.2e}")
        ax.legend()
        ax.grid(alpha=0.3, which="both")
        out = os.path.join(run, "plots", os.path.basename(path)[:-4] + ".png")
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
        written.append(out)
    for path in sorted(glob.glob(os.path.join(run, "*terzaghi.csv"))):
        head, cols = read_csv(path)
        if head is None:
            continue
        c = dict(zip(head, cols))
        fig, ax = plt.subplots(figsize=(6, 5))
        for t in sorted(set(c["t"])):
            rows = sorted((z, p, pe) for tt, z, p, pe in zip(c["t"], c["z"], c["p"], c["p_exact"]) if tt == t)
            line, = ax.plot([r[2] for r in rows], [r[0] for r in rows], "-", lw=1)
            ax.plot([r[1] for r in rows], [r[0] for r in rows], "o", ms=3, color=line.get_color(),
                    label=f"t = {t:g} s")
        ax.invert_yaxis()
        ax.set_xlabel("pore pressure [Pa] (lines: series solution)")
        ax.set_ylabel("depth below the drained boundary [m]")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        out = os.path.join(run, "plots", os.path.basename(path)[:-4] + ".png")
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
        written.append(out)
    for path in sorted(glob.glob(os.path.join(run, "*mandel.csv"))):
        head, cols = read_csv(path)
        if head is None:
            continue
        c = dict(zip(head, cols))
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        ax.semilogx(c["t"], c["p_center_exact"], "k-", label="analytic")
        ax.semilogx(c["t"], c["p_center"], "o", label="poro_solver")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("centre pore pressure [Pa]")
        ax.legend()
        ax.grid(alpha=0.3, which="both")
        out = os.path.join(run, "plots", os.path.basename(path)[:-4] + ".png")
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
    plot_poro_references(run, written)
    plot_coupling(run, written)
    combine_xdmf(run, written)
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
