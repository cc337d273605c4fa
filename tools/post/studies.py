"""Refinement and variant studies, and verification metrics against their references."""
import os

from .figures import plt
from .units import label


def plot_convergence(run, written, metrics):
    """Errors against mesh size for every refinement-study metric NAME_error_N (slope 1 for H1
    norms, 2 otherwise)."""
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
    ax.set_xlabel("h (relative to the coarsest grid) [-]")
    ax.set_ylabel("error [-] (dashed: slope 1 for H1, 2 for L2)")
    ax.set_title("refinement study")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    written.save(fig, "convergence.png", "errors against mesh size")


def references(case):
    """{monitor: reference value} of the case's relative_error metrics with a numeric reference."""
    out = {}
    for m in case.get("metrics") or []:
        if m.get("type") == "relative_error" and isinstance(m.get("reference"), (int, float)):
            out[m["of"]] = float(m["reference"])
    return out


def family(name):
    """Variants named alike but for a trailing number (ps8, ps16, ps32) form one refinement line."""
    return name.rstrip("0123456789") or name


def draw_families(ax, pts, semilogx):
    """Points (unknowns, value, variant), one line per family sorted by unknowns, each point
    labelled with its variant (labels of coinciding points stacked, not overprinted)."""
    groups = {}
    for d, y, n in pts:
        groups.setdefault(family(n), []).append((d, y, n))
    plot = ax.semilogx if semilogx else ax.loglog
    seen = {}
    for f, g in sorted(groups.items()):
        g.sort()
        plot([p[0] for p in g], [p[1] for p in g], "*" if f == "base case" else "o-", ms=6, lw=1, label=f)
        for d, y, n in g:
            k = seen.get((round(d), f"{y:.3g}"), 0)
            seen[(round(d), f"{y:.3g}")] = k + 1
            ax.annotate(n, (d, y), fontsize=7, xytext=(4, 3 - 9 * k), textcoords="offset points")


def plot_variants(run, written, case, metrics, units, base_dofs):
    """A variant study (study.variants): each monitor's final value per variant against the
    variant's unknowns, the reference drawn where the case gives one; and the relative error
    on log axes, variants sorted by their unknowns."""
    variants = [v["name"] for v in (case.get("study") or {}).get("variants") or [] if "name" in v]
    if len(variants) < 2:
        return
    refs = references(case)
    for mon in [m["name"] for m in case.get("monitors") or [] if "name" in m]:
        pts = sorted((metrics[f"{v}_dofs"], metrics[f"{v}_{mon}"], v) for v in variants
                     if isinstance(metrics.get(f"{v}_{mon}"), (int, float))
                     and isinstance(metrics.get(f"{v}_dofs"), (int, float)))
        if isinstance(metrics.get(mon), (int, float)) and isinstance(base_dofs, (int, float)):
            pts = sorted(pts + [(base_dofs, metrics[mon], "base case")])
        if len(pts) < 2:
            continue
        ref = refs.get(mon)
        fig, axes = plt.subplots(1, 2 if ref else 1, figsize=(11 if ref else 6.5, 4.6), squeeze=False)
        draw_families(axes[0, 0], pts, semilogx=True)
        if ref is not None:
            axes[0, 0].axhline(ref, color="k", ls="--", lw=1, label=f"reference {ref:g}")
        axes[0, 0].legend(fontsize=7)
        axes[0, 0].set_xlabel("unknowns [-]")
        axes[0, 0].set_ylabel(label(mon, units.get(mon, "?")))
        axes[0, 0].set_title(f"{mon} per variant")
        axes[0, 0].grid(alpha=0.3, which="both")
        if ref:
            ax = axes[0, 1]
            draw_families(ax, [(d, max(abs(y - ref) / abs(ref), 1e-16), n) for d, y, n in pts], semilogx=False)
            ax.set_xlabel("unknowns [-]")
            ax.set_ylabel(f"|{mon} - reference| / |reference| [-]")
            ax.set_title("relative error per variant")
            ax.legend(fontsize=7)
            ax.grid(alpha=0.3, which="both")
        written.save(fig, f"study_{mon}.png", f"{mon} per study variant against unknowns")


def plot_reference_errors(run, written, case, metrics):
    """Every relative_error metric of the run on one log axis, with the case's bounds where its
    name says them: a verification case's result at a glance (single-step runs have no series)."""
    rows = [(m["name"], metrics[m["name"]]) for m in case.get("metrics") or []
            if m.get("type") == "relative_error" and isinstance(metrics.get(m.get("name")), (int, float))]
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6.5, 1.5 + 0.45 * len(rows)))
    ax.barh([r[0] for r in rows], [max(abs(r[1]), 1e-16) for r in rows], color="tab:blue")
    for i, (_, v) in enumerate(rows):
        ax.annotate(f"{v:.3g}", (max(abs(v), 1e-16), i), fontsize=8, xytext=(3, -3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_xlabel("relative error against the reference [-]")
    ax.set_ylabel("metric")
    ax.set_title(f"{case.get('name', os.path.basename(run))}: errors against the references")
    ax.grid(alpha=0.3, which="both", axis="x")
    ax.invert_yaxis()
    written.save(fig, "reference_errors.png", "relative errors of the run's metrics against their references")
