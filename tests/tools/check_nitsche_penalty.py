#!/usr/bin/env python3
"""The Nitsche penalty must not decide where the fluid sees a body (issue 21, item 1).

  check_nitsche_penalty.py FLUID_SOLVER CFD1_CASE OUT_DIR

Turek-Hron CFD1 at r = 1 (h = 0.00625 at the flag) with the rigid flag translated up by
8.2e-4 (0.13 h, FSI1's tip deflection): the flag's lift falls from about 0.65 to 0.44, the
sensitivity that FSI1's deflection answers to. With the penalty at every quadrature point, a strong
penalty pins the velocity of the cut cells to zero along the whole line through a piece that ends
inside a cell (the flag's corners) and along curves (the cylinder): at 1/gamma = 100 the lift is
24 % higher and hardly follows the translation. With the mean penalty (the default) it must not.
Asserted:
  - mean penalty: the translated flag's lift over 1/gamma = 3, 10, 100 within 2 % (max / min - 1),
    and at 1/gamma = 100 the translation still lowers the lift by at least 90 % of what it does at
    1/gamma = 10;
  - pointwise penalty: the same spread is above 10 % (the scenario discriminates).
"""
import json
import os
import subprocess
import sys

SHIFT = 8.2e-4
X0 = 0.248989794855663


def flag(dy):
    return (f"bodies.fluid.embedded=[{{name: cylinder, circle: {{centre: [0.2, 0.2], radius: 0.05, segments: 512}}}}, "
            f"{{name: flag, polygon: [[0.23, {0.19 + dy}], [0.6, {0.19 + dy}], [0.6, {0.21 + dy}], [0.23, {0.21 + dy}]]}}]")


def lift(solver, case, out, penalty, where, dy):
    run = os.path.join(out, f"{where}_{penalty}_{dy}")
    cmd = [solver, case, "--out", run, "--quiet", "--set", "parameters.r=1", "--set", flag(dy),
           "--set", f"bodies.fluid.stabilisation.nitsche={penalty}",
           "--set", f"bodies.fluid.stabilisation.nitsche_penalty={where}"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)}\n{proc.stderr[-2000:]}")
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)["metrics"]["flag_lift"]


def main():
    solver, case, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    ok = True
    spread = {}
    for where in ("mean", "pointwise"):
        lifts = {p: lift(solver, case, out, p, where, SHIFT) for p in (3, 10, 100)}
        spread[where] = max(lifts.values()) / min(lifts.values()) - 1
        print(f"{where:9s}: flag lift at 1/gamma = 3, 10, 100: "
              + ", ".join(f"{lifts[p]:.5f}" for p in (3, 10, 100)) + f"; spread {100 * spread[where]:.2f} %")
        if where == "mean":
            drop = {p: lift(solver, case, out, p, where, 0.0) - lifts[p] for p in (10, 100)}
            print(f"           the translation lowers the lift by {drop[10]:.4f} (1/gamma = 10), "
                  f"{drop[100]:.4f} (100)")
            if drop[100] < 0.9 * drop[10]:
                print("FAIL: at 1/gamma = 100 the lift no longer follows the flag's position")
                ok = False
    if spread["mean"] > 0.02:
        print(f"FAIL: mean penalty spread {100 * spread['mean']:.2f} % > 2 %")
        ok = False
    if spread["pointwise"] <= 0.10:
        print(f"FAIL: pointwise spread {100 * spread['pointwise']:.2f} % <= 10 %: the scenario does not discriminate")
        ok = False
    print("PASS" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
