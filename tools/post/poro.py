"""Comparisons a poro run writes against its reference solution (leak curve, Terzaghi, Mandel)."""
import glob
import os

from .figures import plt
from .tables import read_table


def leak_curve(c):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.semilogy([s / 1e3 for s in c["solid_stress"]], [q * 1e6 for q in c["leak_rate_1d"]], "k-",
                label="1D reduction")
    ax.semilogy([s / 1e3 for s in c["solid_stress"]], [q * 1e6 for q in c["leak_rate"]], "o", label="poro_solver")
    ax.set_xlabel("solid stress [kPa]")
    ax.set_ylabel("stationary leak rate [mm^2/s per unit depth]")
    ax.set_title(f"max relative difference {max(c['rel_err']):.2e}")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    return fig


def terzaghi(c):
    fig, ax = plt.subplots(figsize=(6, 5))
    for t in sorted(set(c["t"])):
        rows = sorted((z, p, pe) for tt, z, p, pe in zip(c["t"], c["z"], c["p"], c["p_exact"]) if tt == t)
        line, = ax.plot([r[2] for r in rows], [r[0] for r in rows], "-", lw=1)
        ax.plot([r[1] for r in rows], [r[0] for r in rows], "o", ms=3, color=line.get_color(), label=f"t = {t:g} s")
    ax.invert_yaxis()
    ax.set_xlabel("pore pressure [Pa] (lines: series solution)")
    ax.set_ylabel("depth below the drained boundary [m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title("Terzaghi: pore pressure profiles against the series solution")
    return fig


def mandel(c):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.semilogx(c["t"], c["p_center_exact"], "k-", label="analytic")
    ax.semilogx(c["t"], c["p_center"], "o", label="poro_solver")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("centre pore pressure [Pa]")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    ax.set_title("Mandel: centre pore pressure against the analytic solution")
    return fig


def plot_poro_references(run, written):
    """Each reference table a poro run wrote, drawn beside the run's values."""
    for pattern, draw in (("*leak_curve.csv", leak_curve), ("*terzaghi.csv", terzaghi), ("*mandel.csv", mandel)):
        for path in sorted(glob.glob(os.path.join(run, pattern))):
            table = read_table(path)
            if table is None:
                continue
            name = os.path.basename(path)[:-4]
            written.save(draw(table), name + ".png", "poro run against its reference: " + name)
