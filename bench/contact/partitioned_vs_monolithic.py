#!/usr/bin/env python3
"""Partitioned contact against the in-process monolithic semi-smooth Newton, side by side on this
machine (issue 26, item 1): the patch test, Hertz and lift-off, each run

  - partitioned with the broker's interface Newton (the cases as shipped: the solids send their
    contact surfaces' compliance, docs/contact.md),
  - partitioned with IQN-ILS on the multipliers and positions (the cases before the interface
    Newton: the compliance data removed, the acceleration put back),
  - monolithic (build/bin/contact_monolithic, one Newton over both bodies and the multipliers).

Prints per case and method: coupling iterations (or Newton steps) per window; three times, each
the median of --repeat runs with its ratio to the monolithic run: the windows alone (the
partitioned runs' coupling_windows.csv, the monolithic steps_s), the run (the slowest
participant's own wall time from start to exit: process start, case, PETSc, discovery, results;
the monolithic program's wall_s), and the whole command (the orchestrator's post-processing and
plots included); and the contact force against the monolithic one.

  partitioned_vs_monolithic.py [--build build] [--out runs/contact_bench] [--repeat 3]
                               [--csv FILE] [--plot FILE.png]
"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CASES = {  # case -> the IQN-ILS settings it had before the interface Newton
    "contact_patch": "{type: iqn-ils, initial_relaxation: 0.5, filter: 1.0e-10}",
    "hertz": "{type: iqn-ils, initial_relaxation: 0.5, reuse: 4, filter: 1.0e-8}",
    "contact_liftoff": "{type: iqn-ils, initial_relaxation: 0.5, reuse: 4, filter: 1.0e-8}",
}


def iqn_variant(case, out):
    """The case with IQN-ILS instead of the interface Newton, written to out (absolute meshes)."""
    text = open(os.path.join(REPO, "cases", "verify", case + ".yaml")).read()
    text = text.replace("../meshes/", os.path.join(REPO, "cases", "meshes") + "/")
    text = "\n".join(l for l in text.split("\n") if "quantity: compliance" not in l)
    text = re.sub(r"to: \[(\w+), contact\], quantity: force", r"to: [\1], quantity: force", text)
    text = text.replace("acceleration: {type: none}", "acceleration: " + CASES[case])
    path = os.path.join(out, case + "_iqn.yaml")
    open(path, "w").write(text)
    return path


def partitioned(build, case, out):
    t0 = time.time()
    subprocess.run([f"{build}/bin/orchestrator", "run", case, "--out", out, "--force"], check=True,
                   capture_output=True)
    command = time.time() - t0
    rows = list(csv.DictReader(open(f"{out}/coupling_windows.csv")))
    its = [int(r["iterations"]) for r in rows]
    s = json.load(open(f"{out}/summary.json"))
    run = max(json.load(open(f"{out}/reports/{p}.json"))["wall_s"] for p in s["orchestrator"]["participants_launched"])
    return {"command_s": command, "windows_s": sum(float(r["wall_s"]) for r in rows), "run_s": run,
            "per_window": its, "force": s["metrics"]["touch_force"]}


def monolithic(build, case, out):
    t0 = time.time()
    subprocess.run([f"{build}/bin/contact_monolithic", case, "--out", out], check=True, capture_output=True)
    command = time.time() - t0
    s = json.load(open(f"{out}/summary.json"))
    return {"command_s": command, "windows_s": s["steps_s"], "run_s": s["wall_s"],
            "per_window": s["newton_iterations"], "force": s["metrics"]["touch_force"]}


def median_of(runs):
    r = dict(runs[0])
    r["command_s"] = statistics.median(x["command_s"] for x in runs)
    r["windows_s"] = statistics.median(x["windows_s"] for x in runs)
    r["run_s"] = statistics.median(x["run_s"] for x in runs)
    return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--out", default=os.path.join(REPO, "runs", "contact_bench"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    table = []
    for case in CASES:
        shipped = os.path.join(REPO, "cases", "verify", case + ".yaml")
        runs = {
            "interface Newton": [partitioned(a.build, shipped, f"{a.out}/{case}_newton") for _ in range(a.repeat)],
            "IQN-ILS": [partitioned(a.build, iqn_variant(case, a.out), f"{a.out}/{case}_iqn") for _ in range(a.repeat)],
            "monolithic": [monolithic(a.build, shipped, f"{a.out}/{case}_mono") for _ in range(a.repeat)],
        }
        mono = median_of(runs["monolithic"])
        for method, rs in runs.items():
            r = median_of(rs)
            table.append({"case": case, "method": method,
                          "per_window_mean": statistics.mean(r["per_window"]), "per_window_max": max(r["per_window"]),
                          "windows_s": r["windows_s"], "windows_ratio": r["windows_s"] / mono["windows_s"],
                          "run_s": r["run_s"], "run_ratio": r["run_s"] / mono["run_s"],
                          "command_s": r["command_s"], "command_ratio": r["command_s"] / mono["command_s"],
                          "force_rel_diff": abs(r["force"] - mono["force"]) / max(abs(mono["force"]), 1e-300),
                          "per_window": " ".join(map(str, r["per_window"]))})
    print(f"{'case':16} {'method':17} {'its/window':>10} {'max':>4} {'windows s':>10} {'x mono':>7} "
          f"{'run s':>7} {'x mono':>7} {'command s':>10} {'x mono':>7} {'force diff':>10}")
    for r in table:
        print(f"{r['case']:16} {r['method']:17} {r['per_window_mean']:10.1f} {r['per_window_max']:4d} "
              f"{r['windows_s']:10.3f} {r['windows_ratio']:7.2f} {r['run_s']:7.2f} {r['run_ratio']:7.2f} "
              f"{r['command_s']:10.2f} {r['command_ratio']:7.2f} {r['force_rel_diff']:10.1e}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            w.writerows(table)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        methods = ["interface Newton", "IQN-ILS", "monolithic"]
        fig, (bars, lines) = plt.subplots(1, 2, figsize=(10, 3.6))
        for k, method in enumerate(methods):
            rows = [next(r for r in table if r["case"] == c and r["method"] == method) for c in CASES]
            x = [i + (k - 1) * 0.27 for i in range(len(CASES))]
            bars.bar(x, [r["per_window_mean"] for r in rows], 0.27, label=method)
            for xi, r in zip(x, rows):
                bars.text(xi, r["per_window_mean"] * 1.05, f"{r['run_ratio']:.2f}x", ha="center", fontsize=7)
        bars.set_xticks(range(len(CASES)), list(CASES))
        bars.set_yscale("log")
        bars.set_ylabel("iterations (Newton steps) per window")
        bars.set_title("mean per window; labels: run time / monolithic", fontsize=9)
        bars.legend(fontsize=8)
        for r, style in zip([r for r in table if r["case"] == "contact_liftoff"], ["o-", "s--", "^:"]):
            its = list(map(int, r["per_window"].split()))
            lines.plot(range(1, len(its) + 1), its, style, label=r["method"])
        lines.set_title("lift-off: load, unload, separate", fontsize=9)
        lines.set_xlabel("window")
        lines.set_yscale("log")
        lines.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == "__main__":
    main()
