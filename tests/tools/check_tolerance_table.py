#!/usr/bin/env python3
"""The coupling tolerance converges to one answer: run a coupled case with the relative coupling
tolerance of every data set at 1e-4, 1e-6, 1e-8 and 1e-10, tabulate the chosen metrics and their
change against the tightest run, and assert that the change shrinks with the tolerance (the
partitioned fixed point is the monolithic solution, so nothing but the tolerance moves it).

  check_tolerance_table.py ORCHESTRATOR CASE OUT --metrics a,b [--set k=v]... [--data N]

Writes OUT/tolerance_table.md and OUT/tolerance_table.csv.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

TOLS = [1e-4, 1e-6, 1e-8, 1e-10]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--metrics", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--data", type=int, default=2, help="number of convergence measures in the case")
    a = ap.parse_args()
    names = a.metrics.split(",")
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    rows = []
    for tol in TOLS:
        run = os.path.join(a.out, f"tol_{tol:.0e}")
        cmd = [a.orchestrator, "run", a.case, "--out", run, "--force"]
        for s in a.set:
            cmd += ["--set", s]
        for k in range(a.data):
            cmd += ["--set", f"coupling.convergence.{k}.relative={tol}"]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
        if p.returncode != 0:
            print(p.stdout[-3000:], p.stderr[-2000:])
            print(f"FAIL: the run with tolerance {tol} failed")
            return 1
        s = json.load(open(os.path.join(run, "summary.json")))
        rows.append((tol, s["coupling"]["iterations_mean"], [s["metrics"][n] for n in names]))
    ref = rows[-1][2]
    lines = ["| tolerance | iterations | " + " | ".join(names) + " | " +
             " | ".join(f"change of {n}" for n in names) + " |",
             "|" + "---|" * (2 + 2 * len(names))]
    csv = ["tolerance,iterations," + ",".join(names) + "," + ",".join(f"change_{n}" for n in names)]
    change = {}
    for tol, its, vals in rows:
        d = [abs(v - r) / abs(r) for v, r in zip(vals, ref)]
        change[tol] = d
        lines.append(f"| {tol:.0e} | {its:g} | " + " | ".join(f"{v:.10g}" for v in vals) + " | " +
                     " | ".join(f"{x:.2e}" for x in d) + " |")
        csv.append(f"{tol},{its}," + ",".join(repr(v) for v in vals) + "," + ",".join(repr(x) for x in d))
    open(os.path.join(a.out, "tolerance_table.md"), "w").write("\n".join(lines) + "\n")
    open(os.path.join(a.out, "tolerance_table.csv"), "w").write("\n".join(csv) + "\n")
    print("\n".join(lines))
    failures = []
    for j, n in enumerate(names):
        seq = [change[t][j] for t in TOLS[:-1]]
        # Shrinking: each tighter tolerance moves the metric less, down to round-off.
        for k in range(len(seq) - 1):
            if not (seq[k + 1] < seq[k] or seq[k + 1] < 1e-12):
                failures.append(f"{n}: change {seq[k + 1]:.2e} at {TOLS[k + 1]:.0e} is not below "
                                f"{seq[k]:.2e} at {TOLS[k]:.0e}")
        # ... and within a few orders of the tolerance itself.
        for t, x in zip(TOLS[:-1], seq):
            if x > 100 * t:
                failures.append(f"{n}: change {x:.2e} at tolerance {t:.0e} exceeds 100 x the tolerance")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
