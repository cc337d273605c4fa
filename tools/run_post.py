#!/usr/bin/env python3
"""Post-processing of a run directory: plots of every monitored time series (*monitors.csv),
of the coupling (iterations per window, residuals within each window against the tolerance,
time per window, monitors over the iterations of short runs), of refinement and variant
studies, of errors against references, of the final state of every body, the plots the case
asks for, and one results.xdmf that opens every participant's fields (joined to the runs a
restart continues) in ParaView. plots/index.json says what each picture shows.

  run_post.py RUN_DIR        writes RUN_DIR/plots/*.png and RUN_DIR/results.xdmf
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from post import coupling, fields, poro, series, studies, tables, units, xdmf  # noqa: E402
from post.figures import Written, plt  # noqa: E402


def plot_metric_lists(run, written, spec, metrics):
    """A case plot of type metrics_xy: one list metric over another."""
    x, y = metrics.get(spec["x"]), metrics.get(spec["y"])
    if not isinstance(x, list) or not isinstance(y, list):
        return  # the run did not get as far as its metrics
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, y, "o-", lw=1.5)
    if spec.get("log_y"):
        ax.set_yscale("log")
    ax.set_xlabel(spec.get("xlabel", spec["x"]))
    ax.set_ylabel(spec.get("ylabel", spec["y"]))
    ax.set_title(spec.get("title", f"{spec['y']} over {spec['x']}"))
    ax.grid(alpha=0.3)
    written.save(fig, spec["name"] + ".png", f"{spec['y']} over {spec['x']}")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    run = sys.argv[1]
    if not os.path.isdir(run) or not any(os.path.exists(os.path.join(run, f)) for f in ("summary.json", "case.yaml")):
        print(f"run_post.py: '{run}' is not a run directory (no summary.json or case.yaml in it)", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(run, "plots"), exist_ok=True)
    written = Written(run)
    case = tables.case(run)
    summary = tables.summary(run)
    metrics = summary.get("metrics", {})
    monitor_units = units.monitor_units(case)
    series.plot_series(run, written, monitor_units)
    studies.plot_convergence(run, written, metrics)
    studies.plot_variants(run, written, case, metrics, monitor_units, summary.get("dofs"))
    studies.plot_reference_errors(run, written, case, metrics)
    poro.plot_poro_references(run, written)
    coupling.plot_iterations_per_window(run, written)
    coupling.plot_iteration_history(run, written, monitor_units)
    coupling.plot_residuals(run, written, case)
    coupling.plot_time_per_window(run, written)
    for spec in case.get("plots") or []:
        if spec["type"] == "fields":
            fields.plot_case_fields(run, written, spec)
        else:
            plot_metric_lists(run, written, spec, metrics)
    fields.plot_final_states(run, written, case)
    xdmf.combine_xdmf(run, written)
    written.write_index()
    for w in written.files:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
