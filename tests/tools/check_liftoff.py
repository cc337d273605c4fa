#!/usr/bin/env python3
"""Lift-off: the active set grows while loading and is empty after unloading; the same
displacement gives the same force on the way down and up; prints active-set changes per window.

  check_liftoff.py RUN_DIR
"""
import csv
import json
import sys

run = sys.argv[1]
rows = list(csv.DictReader(open(f"{run}/contact_monitors.csv")))
report = json.load(open(f"{run}/reports/contact.json"))
active = [int(float(r["touch_active_nodes"])) for r in rows]
force = [float(r["touch_force"]) for r in rows]
t = [float(r["t"]) for r in rows]
print("t              ", t)
print("active nodes   ", active)
print("force          ", [round(f, 6) for f in force])
print("active-set changes per window", report["active_set_changes"])
print("iteration of the last change ", report["active_set_last_change_iteration"])
print("coupling iterations          ", report["iterations"])
failures = []
peak = active.index(max(active))
if max(active) == 0:
    failures.append("never in contact")
if any(active[i] > active[i + 1] for i in range(peak)):
    failures.append("the active set does not grow while loading")
if active[-1] != 0 or active[-2] != 0:
    failures.append("the active set is not empty after unloading")
# t = 0.25 and t = 1.5 have the same prescribed displacement (0.5 delta): the same state.
i, j = t.index(0.25), t.index(1.5)
if abs(force[i] / force[j] - 1) > 1e-5:
    failures.append(f"force at the same displacement differs: {force[i]} vs {force[j]}")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
