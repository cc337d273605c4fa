#!/usr/bin/env python3
"""The elastic tube with every scheme and acceleration: iterations per window and wall time.

  study.py [--build build] [--out runs/tube_study]

Runs cases/coupling/elastic_tube.yaml as two processes (fluid, solid) for serial- and
parallel-implicit with constant relaxation, Aitken and IQN-ILS, and prints a table (also
written to OUT/tube_study.csv). A variant that reaches 40 iterations in a window fails; the
table says where.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
CASE = os.path.join(REPO, "cases", "coupling", "elastic_tube.yaml")

VARIANTS = [
    ("serial-implicit", "constant", 0.1), ("serial-implicit", "aitken", 0.1),
    ("serial-implicit", "iqn-ils", 0.1), ("parallel-implicit", "constant", 0.1),
    ("parallel-implicit", "aitken", 0.1), ("parallel-implicit", "iqn-ils", 0.1),
]


def run(build, out, scheme, accel, omega):
    tube = os.path.join(build, "bin", "tube_participant")
    sets = [f"coupling.scheme={scheme}", f"coupling.acceleration.type={accel}",
            f"coupling.acceleration.initial_relaxation={omega}"]
    flags = " ".join(f"--set {s}" for s in sets)
    d = os.path.join(out, f"{scheme}_{accel}")
    cmd = [sys.executable, os.path.join(REPO, "tests", "tools", "run_coupled.py"), "--out", d,
           "--timeout", "600"]
    for name in ("fluid", "solid"):
        cmd += ["--participant", name,
                f"{tube} {CASE} --participant {name} --report {{report}} {flags}"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    report = os.path.join(d, "solid.json")
    if proc.returncode != 0 or not os.path.exists(report):
        log = open(os.path.join(d, "fluid.log")).read().strip().splitlines()
        return {"status": "failed: " + (log[-1] if log else "no output")[:140]}
    r = json.load(open(report))
    f = json.load(open(os.path.join(d, "fluid.json")))
    return {"status": "ok", "mean": r["iterations_mean"], "max": r["iterations_max"],
            "total": r["iterations_total"], "wall_s": max(r["wall_s"], f["wall_s"]),
            "coupling_s": f["coupling_s"], "p_mid": f["extra"]["pressure_mid"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--out", default=os.path.join(REPO, "runs", "tube_study"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    print(f"{'scheme':<18} {'acceleration':<10} {'mean':>6} {'max':>4} {'total':>6} {'wall s':>7}  status")
    for scheme, accel, omega in VARIANTS:
        r = run(a.build, a.out, scheme, accel, omega)
        rows.append({"scheme": scheme, "acceleration": accel, "omega": omega, **r})
        if r["status"] == "ok":
            print(f"{scheme:<18} {accel:<10} {r['mean']:6.2f} {r['max']:4d} {r['total']:6d} {r['wall_s']:7.2f}  ok")
        else:
            print(f"{scheme:<18} {accel:<10} {'-':>6} {'-':>4} {'-':>6} {'-':>7}  {r['status']}")
    with open(os.path.join(a.out, "tube_study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["scheme", "acceleration", "omega", "status", "mean", "max",
                                          "total", "wall_s", "coupling_s", "p_mid"])
        w.writeheader()
        for r in rows:
            w.writerow(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())
