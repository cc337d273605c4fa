#!/usr/bin/env python3
"""Schaefer-Turek 2D-1's pressure difference on shifted grids (issue 21, item 1).

  check_shifted_dp.py FLUID_SOLVER CASE OUT_DIR

cases/verify/schaefer_turek_2d1.yaml at D/h = 32 with the uniform part of the grid moved by
(0.3 h, 0), (0.4 h, 0.4 h) and (-0.4 h, -0.4 h). dp = p(0.15, 0.2) - p(0.25, 0.2) is taken at the
cylinder's stagnation points, where the wall velocity is held only by the Nitsche penalty (the
skew form needs it for no stability, but a weak penalty lets the stagnation flow slip):
at 1/gamma = 10 dp is 0.5 - 0.9 % low on shifted grids, at 30 within 0.3 % (docs/fluid.md).
Asserted: 1/gamma = 30: |dp error| <= 0.3 % on each grid; 1/gamma = 10: above 0.5 % on at least
one (the scenario discriminates).
"""
import json
import os
import subprocess
import sys

DP = 0.117520
H = 0.25 / 80
SHIFTS = ((0.3, 0.0), (0.4, 0.4), (-0.4, -0.4))


def dp_error(solver, case, out, dx, dy, penalty):
    x = (f"bodies.fluid.grid.x=[{{to: {0.1 + dx * H}, cells: 20, grading: 0.25}}, "
         f"{{to: {0.35 + dx * H}, cells: 80}}, {{to: 2.2, cells: 120, grading: 16}}]")
    y = (f"bodies.fluid.grid.y=[{{to: {0.1 + dy * H}, cells: 20, grading: 0.25}}, "
         f"{{to: {0.3 + dy * H}, cells: 64}}, {{to: 0.41, cells: 20, grading: 4}}]")
    run = os.path.join(out, f"shift_{dx}_{dy}_{penalty}")
    cmd = [solver, case, "--out", run, "--quiet", "--set", x, "--set", y,
           "--set", f"bodies.fluid.stabilisation.nitsche={penalty}"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)}\n{proc.stderr[-2000:]}")
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)["metrics"]["dp"] / DP - 1


def main():
    solver, case, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    ok = True
    worst = {}
    for penalty in (30, 10):
        errors = [dp_error(solver, case, out, dx, dy, penalty) for dx, dy in SHIFTS]
        worst[penalty] = max(abs(e) for e in errors)
        print(f"1/gamma = {penalty}: dp errors " + ", ".join(f"{100 * e:+.3f} %" for e in errors)
              + " at shifts " + ", ".join(f"({dx:+.1f} h, {dy:+.1f} h)" for dx, dy in SHIFTS))
    if worst[30] > 0.003:
        print(f"FAIL: at 1/gamma = 30 a dp error of {100 * worst[30]:.3f} % > 0.3 %")
        ok = False
    if worst[10] <= 0.005:
        print("FAIL: at 1/gamma = 10 every dp error <= 0.5 %: the scenario does not discriminate")
        ok = False
    print("PASS" if ok else "FAILED")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
