#!/usr/bin/env python3
"""Post-processing of a run directory: plots of every monitored time series (*monitors.csv),
of coupling iterations per window (progress.jsonl), of monitors over the coupling iterations of
short runs (*_iterations.csv), of residuals and time shares (coupling_*.csv), of errors against mesh size for refinement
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


def save(fig, run, name, written):
    out = os.path.join(run, "plots", name)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    written.append(out)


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
            save(fig, run, f"{prefix}{name}.png", written)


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
    save(fig, run, "convergence.png", written)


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
        save(fig, run, os.path.basename(path)[:-4] + ".png", written)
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
        save(fig, run, os.path.basename(path)[:-4] + ".png", written)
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
        save(fig, run, os.path.basename(path)[:-4] + ".png", written)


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
    save(fig, run, "coupling_iterations.png", written)


def read_table(path):
    """A CSV with a header as {column: [values]}, or None when it has no rows."""
    head, cols = read_csv(path) if os.path.exists(path) else (None, None)
    if head is None:
        return None
    return dict(zip(head, cols))


def plot_iteration_history(run, written):
    """Monitored values after every coupling iteration (<participant>_iterations.csv) for runs of
    at most three windows, e.g. a steady FSI problem: how the fixed point was approached, in value
    and as the relative distance to the final iterate."""
    for path in sorted(glob.glob(os.path.join(run, "*_iterations.csv"))):
        if os.path.basename(path) == "coupling_iterations.csv":
            continue
        tab = read_table(path)
        if tab is None or len(set(tab["window"])) > 3:
            continue
        names = [k for k in tab if k not in ("window", "iteration", "t")]
        if not names:
            continue
        k = list(range(1, len(tab["window"]) + 1))
        fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for n in names:
            v = tab[n]
            axes[0].plot(k, [x / (abs(v[-1]) or 1) for x in v], "o-", ms=3, label=f"{n} (final {v[-1]:.6g})")
            d = [abs(x - v[-1]) / (abs(v[-1]) or 1) for x in v[:-1]]
            if any(x > 0 for x in d):
                axes[1].semilogy(k[:-1], [max(x, 1e-16) for x in d], "o-", ms=3, label=n)
        axes[0].set_ylabel("value / |final value|")
        axes[0].legend(fontsize=8)
        axes[1].set_ylabel("|value - final| / |final|")
        axes[1].set_xlabel("coupling iteration (all windows)")
        prefix = os.path.basename(path)[: -len("_iterations.csv")]
        axes[0].set_title(f"{prefix}: monitors over the coupling iterations")
        for ax in axes:
            ax.grid(alpha=0.3, which="both")
        save(fig, run, f"{prefix}_iterations.png", written)


def plot_coupling_tables(run, written):
    """Residual of every data set per iteration, and where the time of each window went."""
    it = read_table(os.path.join(run, "coupling_iterations.csv"))
    if it is not None:
        fig, ax = plt.subplots(figsize=(7, 4))
        k = list(range(1, len(it["window"]) + 1))
        for n in [c for c in it if c.startswith("residual_")]:
            ax.semilogy(k, [max(x, 1e-17) for x in it[n]], "o-", ms=2, lw=1, label=n[len("residual_"):])
        ax.set_xlabel("coupling iteration (all windows)")
        ax.set_ylabel("relative residual")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
        save(fig, run, "coupling_residuals.png", written)
    win = read_table(os.path.join(run, "coupling_windows.csv"))
    if win is not None:
        fig, ax = plt.subplots(figsize=(7, 4))
        w = win["window"]
        bottom = [0.0] * len(w)
        parts = [c for c in win if c.startswith("solve_s_")] + ["overhead_s"]
        for n in parts:
            label = n[len("solve_s_"):] if n.startswith("solve_s_") else "coupling overhead"
            ax.bar(w, win[n], bottom=bottom, label=label, width=0.9)
            bottom = [b + x for b, x in zip(bottom, win[n])]
        ax.set_xlabel("window")
        ax.set_ylabel("wall time [s]")
        total = sum(win["wall_s"])
        ax.set_title(f"time per window (total {total:.1f} s, overhead "
                     f"{100 * sum(win['overhead_s']) / (total or 1):.2f} %)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        save(fig, run, "coupling_time.png", written)


def read_xdmf_steps(path):
    """(time, HDF5 group) of each step of a participant's temporal collection."""
    steps = []
    for grid in ET.parse(path).getroot().iter("Grid"):
        time = grid.find("Time")
        attr = grid.find("Attribute/DataItem")
        if time is not None and attr is not None:
            steps.append((float(time.get("Value")), attr.text.strip().split(":")[1].rsplit("/", 1)[0]))
    return steps


def plot_fields(run, spec, written):
    """Nodal fields of one body on its deformed mesh, one picture per requested time."""
    import h5py  # only needed for this plot
    import matplotlib.tri as mtri

    body = spec["body"]
    xdmf = os.path.join(run, "results", body + ".xdmf")
    if not os.path.exists(xdmf):
        return
    steps = read_xdmf_steps(xdmf)
    with h5py.File(os.path.join(run, "results", body + ".h5"), "r") as h5:
        xy = h5["mesh/geometry"][:, :2]
        quads = h5["mesh/topology"][:]
        triangles = [[q[0], q[1], q[2]] for q in quads] + [[q[0], q[2], q[3]] for q in quads]
        for t in spec["times"]:
            done = [s for s in steps if s[0] <= t + 1e-9]
            if not done:
                continue
            t_out, group = done[-1]
            x = xy + h5[group + "/displacement"][:, :2]
            stretch = spec.get("stretch", 1)
            fields = spec["fields"]
            fig, axes = plt.subplots(len(fields), 1, figsize=(9, 1.2 + 1.6 * len(fields)), squeeze=False)
            tri = mtri.Triangulation(x[:, 0] * 1e3, x[:, 1] * 1e3 * stretch, triangles)
            for ax, name in zip(axes[:, 0], fields):
                pc = ax.tripcolor(tri, h5[group + "/" + name][:], shading="gouraud", cmap="viridis")
                fig.colorbar(pc, ax=ax, label=name)
                ax.set_aspect("auto")
                ax.set_xlabel("x [mm]")
                ax.set_ylabel(f"y [mm] x {stretch:g}" if stretch != 1 else "y [mm]")
            axes[0, 0].set_title(f"{body} at t = {t_out:g} s")
            save(fig, run, f"{spec['name']}_t{t:g}.png", written)


def plot_case_plots(run, written):
    """The plots a case asks for in its `plots:` section."""
    case_path = os.path.join(run, "case.yaml")
    if not os.path.exists(case_path):
        return
    import yaml

    with open(case_path) as f:
        case = yaml.safe_load(f) or {}
    summary = {}
    if os.path.exists(os.path.join(run, "summary.json")):
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f).get("metrics", {})
    for spec in case.get("plots") or []:
        if spec["type"] == "fields":
            plot_fields(run, spec, written)
            continue
        x, y = summary.get(spec["x"]), summary.get(spec["y"])
        if not isinstance(x, list) or not isinstance(y, list):
            continue  # the run did not get as far as its metrics
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(x, y, "o-", lw=1.5)
        if spec.get("log_y"):
            ax.set_yscale("log")
        ax.set_xlabel(spec.get("xlabel", spec["x"]))
        ax.set_ylabel(spec.get("ylabel", spec["y"]))
        ax.grid(alpha=0.3)
        save(fig, run, spec["name"] + ".png", written)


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
    plot_iteration_history(run, written)
    plot_coupling_tables(run, written)
    plot_case_plots(run, written)
    combine_xdmf(run, written)
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
