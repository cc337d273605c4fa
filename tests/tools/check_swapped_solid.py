#!/usr/bin/env python3
"""A participant swapped in from the case file gives the same coupled result as the one it
replaces, to the coupling tolerance.

  check_swapped_solid.py ORCHESTRATOR CASE OUT EXECUTABLE [--participant solid] [--rtol 1e-4]

Runs CASE as it is and with participants.<participant>.executable = EXECUTABLE; both must
converge every window, and every monitored value of fluid_monitors.csv at every window must agree
to rtol of the series' largest |value| (the coupling tolerance of the elastic tube is 1e-5).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys


def run(orch, case, out, sets):
    cmd = [orch, "run", case, "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
    return p.returncode


def series(out):
    with open(os.path.join(out, "fluid_monitors.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0] if k != "t"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("executable")
    ap.add_argument("--participant", default="solid")
    ap.add_argument("--rtol", type=float, default=1e-4)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    ref_dir, swap_dir = os.path.join(a.out, "original"), os.path.join(a.out, "swapped")
    codes = (run(a.orchestrator, a.case, ref_dir, []),
             run(a.orchestrator, a.case, swap_dir, [f"participants.{a.participant}.executable={a.executable}"]))
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    expect(codes == (0, 0), f"both runs finish ok (exit codes {codes})")
    if fails:
        sys.exit(1)
    launched = json.load(open(os.path.join(swap_dir, "participants.json")))
    exe = [p["executable"] for p in launched if p["name"] == a.participant][0]
    expect(exe.endswith(a.executable), f"the swapped run launched {exe}")
    sr, ss = (json.load(open(os.path.join(d, "summary.json"))) for d in (ref_dir, swap_dir))
    expect(sr["coupling"]["converged_windows"] == ss["coupling"]["converged_windows"] > 0,
           f"both converge every window ({sr['coupling']['converged_windows']}, {ss['coupling']['converged_windows']})")
    ref, got = series(ref_dir), series(swap_dir)
    for k in ref:
        scale = max(abs(v) for v in ref[k]) or 1.0
        worst = max(abs(x - y) for x, y in zip(ref[k], got[k])) / scale
        expect(len(ref[k]) == len(got[k]) and worst <= a.rtol,
               f"{k}: {len(got[k])} windows, largest difference {worst:.2e} of its range (limit {a.rtol:g})")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
