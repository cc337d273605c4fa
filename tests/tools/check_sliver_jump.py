#!/usr/bin/env python3
"""A body edge sliding off a grid line must not make the fluid force jump.

  check_sliver_jump.py FLUID_SOLVER CFD1_CASE OUT_DIR

Turek-Hron CFD1 at r = 2: the flag's tip edge x = 0.6 lies on a grid line; moving its lower half
(or its upper half) by 1e-6 into the flag leaves cells of fluid fraction 3e-4 behind that half.
The lift may change by O(1e-6); measured without cell aggregation it changes by 1.65 % (the
sliver cells' own polynomials carry the boundary terms), with aggregation (cut.aggregate_fraction 0.01) 0.23 %.
Asserted: with aggregation the half difference is below 0.5 %, without it above 1 % (the
scenario discriminates).
"""
import json
import os
import subprocess
import sys

solver, case, out = sys.argv[1], sys.argv[2], sys.argv[3]


def lift(lower, upper, aggregate):
    flag = (f"bodies.fluid.embedded=[{{name: cylinder, circle: {{centre: [0.2, 0.2], radius: 0.05, segments: 512}}}}, "
            f"{{name: flag, polygon: [[0.23, 0.19], [{lower}, 0.19], [{lower}, 0.2], [{upper}, 0.2], [{upper}, 0.21], "
            f"[0.23, 0.21]]}}]")
    run = os.path.join(out, f"{lower}_{upper}_{aggregate}")
    p = subprocess.run([solver, case, "--out", run, "--quiet", "--set", "parameters.r=2", "--set", flag,
                        "--set", f"bodies.fluid.cut.aggregate_fraction={aggregate}"], capture_output=True, text=True)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
        sys.exit(1)
    return json.load(open(os.path.join(run, "summary.json")))["metrics"]["lift"]


ok = True
aligned = lift(0.6, 0.6, 0.01)  # no cell below 0.01 here: the same with and without aggregation
for aggregate, bound in [(0.01, 0.005), (0, 0.01)]:
    lower, upper = lift(0.599999, 0.600001, aggregate), lift(0.600001, 0.599999, aggregate)
    jump = 0.5 * abs(upper - lower) / aligned
    passed = jump < bound if aggregate else jump > bound
    ok = ok and passed
    print(f"aggregate_fraction {aggregate}: lift aligned {aligned:.5f}, lower half in {lower:.5f}, upper half in "
          f"{upper:.5f}: half difference {100 * jump:.2f} % ({'<' if aggregate else '>'} {100 * bound:.1f} %: "
          f"{'ok' if passed else 'FAIL'})")
sys.exit(0 if ok else 1)
