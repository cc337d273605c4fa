#!/usr/bin/env python3
"""The coupled fluid-poro manufactured solution (cases/verify/fpi_mms.yaml) at several
resolutions: the observed L2 rates of the fluid's velocity and pressure and of the layer's d, v
and p between the last two resolutions must reach the given bounds.

  check_fpi_mms.py ORCHESTRATOR CASE OUT --cells 8,16,32,64 [--set k=v]... --min NAME=RATE...

NAME is fluid_vel_l2, fluid_p_l2, layer_d_l2, layer_v_l2, layer_p_l2 (report extras
<participant>_<error>); the fluid grid is n x n, the layer's mesh n x n/2.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--cells", default="8,16,32,64")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--min", action="append", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    cells = [int(c) for c in a.cells.split(",")]
    errors = []
    for n in cells:
        out = os.path.join(a.out, f"n{n}")
        cmd = [a.orchestrator, "run", a.case, "--out", out, "--force", "--set", f"bodies.fluid.grid.cells=[{n},{n}]",
               "--set", f"bodies.layer.mesh.cells=[{n},{n // 2}]"]
        for s in a.set:
            cmd += ["--set", s]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            print(p.stdout[-3000:], p.stderr[-2000:])
            print(f"FAIL: the run on {n} cells failed")
            sys.exit(1)
        s = json.load(open(os.path.join(out, "summary.json")))
        m = s["metrics"]
        e = {k[:-6]: m[k] for k in m if k.endswith("_error")}
        e["iterations"] = s["coupling"]["iterations_max"]
        errors.append(e)
    names = [k for k in errors[0] if k != "iterations"]
    print("cells  coupling its  " + "  ".join(f"{k:>14}" for k in names))
    for n, e in zip(cells, errors):
        print(f"{n:5d}  {e['iterations']:12d}  " + "  ".join(f"{e[k]:14.4e}" for k in names))
    rates = {k: math.log(errors[-2][k] / errors[-1][k]) / math.log(cells[-1] / cells[-2]) for k in names}
    print("rates  " + "  ".join(f"{k}={r:.2f}" for k, r in rates.items()))
    fails = []
    for spec in a.min:
        k, bound = spec.split("=")
        ok = k in rates and rates[k] >= float(bound)
        print(("ok:   " if ok else "FAIL: ") + f"{k} rate {rates.get(k, float('nan')):.2f} >= {bound}")
        if not ok:
            fails.append(k)
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
