#!/usr/bin/env python3
"""`orchestrator sweep` over the coupling tolerance of the membrane chain: three runs, sweep.csv
with one row each and the error column shrinking with the tolerance, and the plots.

  check_sweep.py ORCHESTRATOR CASE OUT
"""
import csv
import os
import shutil
import subprocess
import sys

orch, case, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
p = subprocess.run([orch, "sweep", case, "--set", "parameters.tol=1e-4,1e-6,1e-8",
                    "--fix", "coupling.acceleration.type=aitken", "--metric", "patch0_rel_error_0",
                    "--out", out], capture_output=True, text=True, timeout=600)
print(p.stdout[-3000:], p.stderr[-1000:])
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
errors = [float(r["patch0_rel_error_0"]) for r in rows]
print("errors by tolerance:", errors)
failures = []
if p.returncode != 0:
    failures.append(f"exit {p.returncode}")
if len(rows) != 3 or any(r["status"] != "ok" for r in rows):
    failures.append(f"rows: {rows}")
if not (errors[0] > errors[1] > errors[2]):
    failures.append("the error does not shrink with the tolerance")
for plot in ["sweep_patch0_rel_error_0_vs_wall.png", "sweep_patch0_rel_error_0_vs_parameter.png"]:
    if not os.path.exists(os.path.join(out, plot)):
        failures.append(f"no {plot}")
# `plot` of the sweep's folder says it is a sweep and what to give instead (issue 25, item 10)
q = subprocess.run([orch, "plot", out], capture_output=True, text=True, timeout=60)
if q.returncode != 2 or "is a sweep" not in q.stderr:
    failures.append(f"plot of a sweep folder: exit {q.returncode}, {q.stderr.strip()}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
