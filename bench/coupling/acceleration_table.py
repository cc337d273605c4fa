#!/usr/bin/env python3
"""IQN-ILS (each case's own settings) against IQN-IMVJ on the coupled families, side by side:
iterations per window (mean and max), wall time and the largest relative difference of the
case's metrics (the joint fixed point must not move beyond the coupling tolerance).

  acceleration_table.py [--build build] [--out /tmp/asperity-acceleration] [--quick]
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CASES = [  # name, case, overrides, metric compared
    ("elastic tube", "coupling/elastic_tube.yaml", [], "mid_pressure"),
    ("FSI1 (half grid)", "verify/turek_hron_fsi1.yaml", ["parameters.r=0.5"], "uy_A"),
    ("FSI3 start-up, half grid", "verify/turek_hron_fsi3.yaml", ["parameters.r=0.5", "parameters.dt=0.01"], "drag"),
    ("FSI3 start-up, case grid", "verify/turek_hron_fsi3.yaml", [], "drag"),
    ("FSI2 start-up, half grid", "verify/turek_hron_fsi2.yaml", ["parameters.r=0.5", "time.end=0.5"], "drag"),
    ("Hertz contact", "verify/hertz.yaml", [], "touch_force"),
    ("contact lift-off", "verify/contact_liftoff.yaml", [], "touch_force"),
]


def run(orch, case, out, sets):
    cmd = [orch, "run", os.path.join(ROOT, "cases", case), "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, capture_output=True, text=True)
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default="/tmp/asperity-acceleration")
    ap.add_argument("--quick", action="store_true", help="skip the case-grid FSI3 start-up")
    a = ap.parse_args()
    orch = os.path.join(a.build, "bin", "orchestrator")
    print(f"{'case':26s} | {'IQN-ILS: windows, its total, mean/max, wall':>44s} | "
          f"{'IQN-IMVJ: windows, its total, mean/max, wall':>45s} | metric difference")
    for name, case, sets, metric in CASES:
        if a.quick and name.endswith("case grid"):
            continue
        tag = name.replace(" ", "_").replace(",", "").replace("(", "").replace(")", "")
        s1 = run(orch, case, os.path.join(a.out, tag + "_ils"), sets)
        s2 = run(orch, case, os.path.join(a.out, tag + "_imvj"), sets + ["coupling.acceleration.type=iqn-imvj"])
        cells = []
        for s in (s1, s2):
            c = s.get("coupling", {})
            ok = s.get("status") == "ok"
            cells.append(f"{c.get('converged_windows', 0):4d} {c.get('iterations_total', 0):6d} "
                         f"{c.get('iterations_mean', 0):7.2f} / {c.get('iterations_max', 0):<4d}"
                         f"{'' if ok else ' FAILED'} {s.get('wall_s', 0):6.1f} s")
        m1, m2 = s1.get("metrics", {}).get(metric), s2.get("metrics", {}).get(metric)
        diff = abs(m1 - m2) / abs(m1) if m1 and m2 is not None else float("nan")
        print(f"{name:26s} | {cells[0]:>44s} | {cells[1]:>45s} | {metric} {diff:8.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
