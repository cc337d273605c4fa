#!/usr/bin/env python3
"""The partitioned contact result converges to the monolithic one as the coupling tolerance
tightens (the fixed point of the coupled iteration is the monolithic solution).

  check_contact_tolerance.py ORCHESTRATOR CONTACT_MONOLITHIC CASE OUT [--positions a,b] [--set k=v]...

Runs the monolithic reference once and the partitioned case at multiplier tolerances 1e-4, 1e-6,
1e-8 (relative; the position data sets named by --positions, which the broker's interface Newton
needs measured, at 1e-2 of it absolute: the interface displacements are ~1e-2); compares the multipliers (max difference over the slave nodes, relative to the peak) and the
total force; prints the table (also OUT/tolerance.csv) with coupling iterations against Newton steps.
"""
import csv
import json
import os
import shutil
import subprocess
import sys


def read(path):
    return [dict((k, float(v)) for k, v in r.items()) for r in csv.DictReader(open(path))]


def main():
    orch, mono, case, out = sys.argv[1:5]
    sets, positions = [], []
    for i, a in enumerate(sys.argv):
        if a == "--set":
            sets += ["--set", sys.argv[i + 1]]
        if a == "--positions":
            positions = sys.argv[i + 1].split(",")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    p = subprocess.run([mono, case, "--out", f"{out}/monolithic"] + sets, capture_output=True, text=True)
    print(p.stdout, p.stderr)
    if p.returncode:
        return 1
    ref = read(f"{out}/monolithic/contact_touch.csv")
    newton = json.load(open(f"{out}/monolithic/summary.json"))["newton_iterations"]
    peak = max(r["lambda"] for r in ref)
    force_ref = sum(r["lambda"] * r["weight"] for r in ref)
    rows, failures = [], []
    for tol in ["1e-4", "1e-6", "1e-8"]:
        d = f"{out}/partitioned_{tol}"
        measures = [f"{{data: lambda, relative: {tol}}}"]
        measures += [f"{{data: {p}, absolute: {float(tol) * 1e-2:g}}}" for p in positions]
        cmd = [orch, "run", case, "--out", d, "--force", "--set", f"coupling.convergence=[{', '.join(measures)}]"] + sets
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode:
            print(p.stdout[-2000:], p.stderr[-1000:])
            failures.append(f"partitioned run at {tol} failed")
            continue
        part = read(f"{d}/contact_touch.csv")
        s = json.load(open(f"{d}/summary.json"))
        err = max(abs(a["lambda"] - b["lambda"]) for a, b in zip(part, ref)) / peak
        ferr = abs(sum(r["lambda"] * r["weight"] for r in part) / force_ref - 1)
        rows.append({"tolerance": tol, "lambda_max_rel_diff": err, "force_rel_diff": ferr,
                     "coupling_iterations_mean": s["coupling"]["iterations_mean"],
                     "coupling_iterations_max": s["coupling"]["iterations_max"],
                     "monolithic_newton_per_step": " ".join(map(str, newton))})
    print(f"{'tolerance':>10} {'lambda diff':>12} {'force diff':>12} {'coupling its mean':>18}  monolithic Newton")
    for r in rows:
        print(f"{r['tolerance']:>10} {r['lambda_max_rel_diff']:12.3e} {r['force_rel_diff']:12.3e} "
              f"{r['coupling_iterations_mean']:18.1f}  {r['monolithic_newton_per_step']}")
    with open(f"{out}/tolerance.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    diffs = [r["lambda_max_rel_diff"] for r in rows]
    if len(diffs) != 3 or not (diffs[0] > diffs[1] > diffs[2]):
        failures.append(f"the difference does not shrink with the tolerance: {diffs}")
    if diffs and diffs[-1] > 1e-6:
        failures.append(f"at tolerance 1e-8 the multipliers still differ by {diffs[-1]:.2e}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
