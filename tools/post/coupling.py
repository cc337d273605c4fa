"""How the coupling went: iterations per window, the residual of every data set within each
window against its tolerance, monitors over the iterations of short runs, time per window."""
import glob
import json
import os

from .figures import plt
from .tables import read_table


def plot_iterations_per_window(run, written):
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
    ax.set_ylabel("coupling iterations [-]")
    ax.set_title(f"coupling iterations per window (mean "
                 f"{sum(w['iteration'] for w in windows) / len(windows):.2f})")
    ax.grid(alpha=0.3)
    written.save(fig, "coupling_iterations.png", "coupling iterations per window")


def tolerances(case):
    """{data: relative tolerance} of the case's convergence measures."""
    out = {}
    for m in (case.get("coupling") or {}).get("convergence") or []:
        if "data" in m and "relative" in m:
            out[m["data"]] = float(m["relative"])
    return out


def plot_residuals(run, written, case):
    """One panel per data set: the relative residual over the iterations of each window, one line
    per window coloured by its time (readable for hundreds of windows), the tolerance dashed."""
    it = read_table(os.path.join(run, "coupling_iterations.csv"))
    if it is None:
        return
    data = [c[len("residual_"):] for c in it if c.startswith("residual_")]
    if not data:
        return
    tol = tolerances(case)
    windows = sorted(set(int(w) for w in it["window"]))
    t_of = {}
    for w, t in zip(it["window"], it["t"]):
        t_of[int(w)] = t
    t_lo, t_hi = min(t_of.values()), max(t_of.values())
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(len(data), 1, figsize=(7, 1.2 + 2.6 * len(data)), squeeze=False, sharex=True,
                             layout="constrained")
    alpha = 0.9 if len(windows) <= 20 else max(0.15, 20.0 / len(windows))
    for ax, d in zip(axes[:, 0], data):
        r = it["residual_" + d]
        for w in windows:
            rows = [i for i, x in enumerate(it["window"]) if int(x) == w]
            c = cmap(0.0 if t_hi == t_lo else (t_of[w] - t_lo) / (t_hi - t_lo))
            ax.semilogy([int(it["iteration"][i]) for i in rows], [max(r[i], 1e-17) for i in rows], "-", lw=0.8,
                        color=c, alpha=alpha)
        if d in tol:
            ax.axhline(tol[d], color="k", ls="--", lw=1, label=f"tolerance {tol[d]:g}")
            ax.legend(fontsize=8, loc="upper right")
        ax.set_ylabel(f"{d}: relative residual [-]")
        ax.set_xlabel("coupling iteration within the window [-]")
        ax.set_title(f"{d}: residual within each window ({len(windows)} window{'s' if len(windows) > 1 else ''})")
        ax.grid(alpha=0.3, which="both")
    if len(windows) > 1:
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(t_lo, t_hi))
        fig.colorbar(sm, ax=list(axes[:, 0]), label="t [s] (window end)")
    written.save(fig, "coupling_residuals.png", "relative residual per data set within each window, with tolerance")


def plot_time_per_window(run, written):
    win = read_table(os.path.join(run, "coupling_windows.csv"))
    if win is None:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    w = win["window"]
    bottom = [0.0] * len(w)
    parts = [c for c in win if c.startswith("solve_s_")] + ["overhead_s"]
    for n in parts:
        name = n[len("solve_s_"):] if n.startswith("solve_s_") else "coupling overhead"
        ax.bar(w, win[n], bottom=bottom, label=name, width=0.9)
        bottom = [b + x for b, x in zip(bottom, win[n])]
    ax.set_xlabel("window [-]")
    ax.set_ylabel("wall time [s]")
    total = sum(win["wall_s"])
    ax.set_title(f"time per window (total {total:.1f} s, overhead "
                 f"{100 * sum(win['overhead_s']) / (total or 1):.2f} %)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    written.save(fig, "coupling_time.png", "wall time per window by participant")


def plot_iteration_history(run, written, units):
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
            axes[0].plot(k, [x / (abs(v[-1]) or 1) for x in v], "o-", ms=3,
                         label=f"{n} (final {v[-1]:.6g} {units.get(n, '')})")
            d = [abs(x - v[-1]) / (abs(v[-1]) or 1) for x in v[:-1]]
            if any(x > 0 for x in d):
                axes[1].semilogy(k[:-1], [max(x, 1e-16) for x in d], "o-", ms=3, label=n)
        axes[0].set_ylabel("value / |final value| [-]")
        axes[0].set_xlabel("coupling iteration (all windows) [-]")
        axes[0].legend(fontsize=8)
        axes[1].set_ylabel("|value - final| / |final| [-]")
        axes[1].set_xlabel("coupling iteration (all windows) [-]")
        prefix = os.path.basename(path)[: -len("_iterations.csv")]
        axes[0].set_title(f"{prefix}: monitors over the coupling iterations")
        axes[1].set_title("distance to the final iterate")
        for ax in axes:
            ax.grid(alpha=0.3, which="both")
        written.save(fig, f"{prefix}_iterations.png", f"{prefix} monitors over the coupling iterations")
