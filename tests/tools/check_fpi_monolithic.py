#!/usr/bin/env python3
"""Partitioned = monolithic for a fluid-poro case (issue 22, verification 4): the in-process
monolithic Newton over the fluid and the layer together (build/bin/fpi_monolithic) against the
partitioned runs with each acceleration, for each permeability and coupling tolerance.

  check_fpi_monolithic.py ORCHESTRATOR MONOLITHIC CASE OUT --k 1e-3,1e-9
          [--accelerations constant:0.25,aitken,iqn-ils] [--tolerances 1e-5,1e-8] [--factor F]
          [--max-iterations N] [--max-jacobian-error E]

An acceleration may name its (initial) relaxation after a colon. For every K the monolithic
reference runs once (with --check-jacobian on the first K: each block
of its Jacobian against differences of both residuals within E); every partitioned run must
converge in fewer than N iterations per window, and each monitor the reference evaluates must
match it within F x tolerance (relative to the largest monitored magnitude, plus 1e-11 for the
12 digits the monitors are written with). Prints the table.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    return p.returncode, p.stdout + p.stderr


def summary(out):
    path = os.path.join(out, "summary.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("monolithic")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--k", required=True)
    ap.add_argument("--accelerations", default="constant,aitken,iqn-ils")
    ap.add_argument("--tolerances", default="1e-8")
    ap.add_argument("--factor", type=float, default=10.0)
    ap.add_argument("--max-iterations", type=int, default=40)
    ap.add_argument("--max-jacobian-error", type=float, default=1e-5)
    a = ap.parse_args()
    failures = []
    print(f"{'K':>8}  {'acceleration':12} {'tolerance':>9}  {'iterations':>10}  {'largest difference':>18}")
    for n, k in enumerate(float(x) for x in a.k.split(",")):
        ref_out = os.path.join(a.out, f"K{k:g}_monolithic")
        shutil.rmtree(ref_out, ignore_errors=True)
        cmd = [a.monolithic, a.case, "--out", ref_out, "--set", f"parameters.K={k!r}"]
        rc, log = run(cmd + (["--check-jacobian"] if n == 0 else []))
        ref = summary(ref_out)
        if rc != 0 or ref.get("status") != "ok":
            failures.append(f"K = {k:g}: the monolithic reference failed: {log[-800:]}")
            continue
        newton = len(ref["newton_residuals"][-1]) - 1
        for block, err in ref.get("jacobian_check", {}).items():
            print(f"  Jacobian block {block}: largest difference / largest entry {err if err is None else f'{err:.2e}'}")
            if err is None or err > a.max_jacobian_error:  # None: a value was not finite
                failures.append(f"K = {k:g}: Jacobian block {block} differs from differences by {err:.2e}")
        mono = ref["metrics"]
        scale = max(abs(v) for v in mono.values())
        print(f"{k:8.1e}  {'monolithic':12} {'':>9}  {newton:>10}  (Newton, {ref['dofs']} unknowns)")
        for tol in (float(t) for t in a.tolerances.split(",")):
            for acc in a.accelerations.split(","):
                kind, _, omega = acc.partition(":")
                out = os.path.join(a.out, f"K{k:g}_{kind}{omega}_{tol:g}")
                shutil.rmtree(out, ignore_errors=True)
                relax = ["--set", f"coupling.acceleration.initial_relaxation={omega}"] if omega else []
                rc, log = run([a.orchestrator, "run", a.case, "--out", out, "--force", "--set", f"parameters.K={k!r}",
                               "--set", f"coupling.acceleration.type={kind}", "--set", "coupling.max_iterations=100"] + relax + [
                               "--set", f"coupling.convergence.0.relative={tol!r}",
                               "--set", f"coupling.convergence.1.relative={tol!r}"])
                s = summary(out)
                if rc != 0 or s.get("status") != "ok":
                    failures.append(f"K = {k:g}, {acc}, tolerance {tol:g}: the partitioned run failed: {log[-600:]}")
                    continue
                its = s["coupling"]["iterations_max"]
                diff = max(abs(s["metrics"][m] - v) / scale for m, v in mono.items())
                print(f"{k:8.1e}  {acc:12} {tol:9.0e}  {its:>10}  {diff:18.2e}", flush=True)
                if its >= a.max_iterations:
                    failures.append(f"K = {k:g}, {acc}: {its} iterations (stalls: limit {a.max_iterations})")
                if diff > a.factor * tol + 1e-11:
                    failures.append(f"K = {k:g}, {acc}, tolerance {tol:g}: partitioned and monolithic differ by "
                                    f"{diff:.2e} (bound {a.factor * tol + 1e-11:.1e})")
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
