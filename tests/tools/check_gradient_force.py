#!/usr/bin/env python3
"""Water at rest under a gradient body force (issue 21, item 2).

  check_gradient_force.py ORCHESTRATOR CASE OUT_DIR

cases/verify/fluid_gradient_force.yaml on 16^2, 32^2, 64^2 cells, rho = 1000, mu = 1e-3. The exact
velocity is zero, so the discrete velocity is the spurious flow. Asserted:
  - steady without grad-div (nu_gd = 0): Newton fails (the scenario discriminates);
  - steady with the case's nu_gd: converges on every grid, the spurious velocity's L2 rate >= 1.9
    between each pair of grids (Q1's optimal rate is 2), and on 32^2 and 64^2 its size in cut
    cells (the mean over cut cells of the cell RMS of the nodal speed) is within 2x of its size
    in uncut cells;
  - transient (backward Euler / BDF2, dt 0.1 to t = 2), default stabilisation: converges on every
    grid; with nu_gd: converges and the rate is >= 1.8 on each pair, >= 1.9 on the finest.
"""
import json
import os
import subprocess
import sys

import h5py
import numpy as np

GRIDS = (16, 32, 64)


def run(orch, case, out, *sets):
    args = [orch, "run", case, "--out", out, "--force"]
    for s in sets:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True)
    with open(os.path.join(out, "summary.json")) as f:
        return proc.returncode, json.load(f)


def cut_over_uncut(path):
    """Mean cell RMS of the nodal speed over cut cells / over uncut cells, at the last step."""
    with h5py.File(path) as f:
        step = f[sorted(k for k in f if k.startswith("step_"))[-1]]
        frac = step["fluid_fraction"][:]
        speed = np.linalg.norm(step["velocity"][:, :2], axis=1)
        rms = np.sqrt((speed[f["mesh/topology"][:]] ** 2).mean(axis=1))
    cut, full = (frac > 0) & (frac < 1 - 1e-12), frac >= 1 - 1e-12
    return rms[cut].mean() / rms[full].mean()


def main():
    orch, case, out = sys.argv[1:4]
    ok = True

    def expect(cond, what):
        nonlocal ok
        print(("ok   " if cond else "FAIL ") + what)
        ok = ok and cond

    code, s = run(orch, case, os.path.join(out, "steady_plain"), "parameters.nu_gd=0")
    expect(code != 0 and s.get("status") == "failed", "steady, nu_gd = 0: Newton fails (status %s)" % s.get("status"))

    code, s = run(orch, case, os.path.join(out, "steady"))
    m = s.get("metrics", {})
    expect(code == 0, "steady with nu_gd: converged on every grid")
    if code == 0:
        errs = [m["vel_l2_error_%d" % n] for n in GRIDS]
        rates = [m["vel_l2_rate_%d" % n] for n in GRIDS[1:]]
        print("  spurious velocity L2:", " ".join("%.3g" % e for e in errs), " rates:",
              " ".join("%.2f" % r for r in rates), " Newton steps:",
              [m["newton_iterations_mean_%d" % n] for n in GRIDS])
        expect(min(rates) >= 1.9, "spurious velocity rate >= 1.9 (%.2f)" % min(rates))
        for n in GRIDS:
            r = cut_over_uncut(os.path.join(out, "steady", "results", "n%d_fluid.h5" % n))
            print("  n = %d: spurious flow in cut cells / uncut cells %.2f" % (n, r))
            if n > GRIDS[0]:
                expect(r <= 2, "n = %d: cut-cell spurious flow within 2x of uncut cells (%.2f)" % (n, r))

    transient = ["time.mode=dynamic", "time.end=2", "time.step=0.1"]
    code, s = run(orch, case, os.path.join(out, "transient_plain"), "parameters.nu_gd=0", *transient)
    expect(code == 0, "transient, nu_gd = 0: converged on every grid")
    if code == 0:
        m = s["metrics"]
        print("  spurious velocity L2:", " ".join("%.3g" % m["vel_l2_error_%d" % n] for n in GRIDS))
    code, s = run(orch, case, os.path.join(out, "transient"), *transient)
    expect(code == 0, "transient with nu_gd: converged on every grid")
    if code == 0:
        m = s["metrics"]
        rates = [m["vel_l2_rate_%d" % n] for n in GRIDS[1:]]
        print("  spurious velocity L2:", " ".join("%.3g" % m["vel_l2_error_%d" % n] for n in GRIDS))
        # dt is fixed while h falls: the coarse pair is at 1.89, the fine one at 2.17
        expect(min(rates) >= 1.8 and rates[-1] >= 1.9,
               "transient spurious velocity rates >= 1.8, finest pair >= 1.9 (%s)" % " ".join("%.2f" % r for r in rates))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
