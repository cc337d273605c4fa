#!/usr/bin/env python3
"""Partitioned fluid-poro iterations over the permeability (issue 22, verification 4): the porous
plug between two reservoirs (cases/verify/fpi_plug.yaml) for permeabilities K and the
accelerations constant, Aitken and IQN-ILS. The coupled solution is Darcy's uniform flow,
q = K p_in / (mu L), for every K: the partitioned fixed point is compared with it.

  check_fpi_permeability_sweep.py ORCHESTRATOR CASE OUT --k 1e-6,1e-9,1e-12
          [--accelerations constant,aitken,iqn-ils] [--max-iterations N] [--max-error E] [--csv F]

Every run must converge (no stall: fewer than N iterations) with the flux within E of Darcy's.
Prints the table of iterations; --csv writes it.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--k", required=True)
    ap.add_argument("--accelerations", default="constant,aitken,iqn-ils")
    ap.add_argument("--max-iterations", type=int, default=30)
    ap.add_argument("--max-error", type=float, default=0.005)
    ap.add_argument("--csv")
    a = ap.parse_args()
    ks = [float(k) for k in a.k.split(",")]
    accs = a.accelerations.split(",")
    rows, failures = [], []
    for k in ks:
        for acc in accs:
            out = os.path.join(a.out, f"K{k:g}_{acc}")
            shutil.rmtree(out, ignore_errors=True)
            cmd = [a.orchestrator, "run", a.case, "--out", out, "--force", "--set", f"parameters.K={k!r}",
                   "--set", f"coupling.acceleration.type={acc}", "--set", "coupling.max_iterations=60"]
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
            summary = {}
            if os.path.exists(os.path.join(out, "summary.json")):
                with open(os.path.join(out, "summary.json")) as f:
                    summary = json.load(f)
            its = summary.get("coupling", {}).get("iterations_max")
            err = summary.get("metrics", {}).get("flux_rel_error")
            ok = p.returncode == 0 and summary.get("status") == "ok"
            rows.append((k, acc, its, err, ok))
            print(f"K = {k:8.1e}  {acc:9s}  iterations {its}  flux error {err}  {'ok' if ok else 'FAILED'}", flush=True)
            if not ok:
                failures.append(f"K = {k:g}, {acc}: run failed ({p.returncode}): {p.stdout[-600:]}")
            elif not its < a.max_iterations:
                failures.append(f"K = {k:g}, {acc}: {its} iterations (stall limit {a.max_iterations})")
            elif not err <= a.max_error:
                failures.append(f"K = {k:g}, {acc}: flux error {err:.3e} > {a.max_error}")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("permeability,acceleration,iterations,flux_rel_error,ok\n")
            for r in rows:
                f.write(",".join(str(v) for v in r) + "\n")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
