#!/usr/bin/python3
"""How the CutFEM fluid's force on the Turek-Hron flag depends on where the grid cuts it.

  bench/fsi/cut_sensitivity.py [--quick] [--out DIR]

1. CFD1 (rigid flag, cases/verify/turek_hron_cfd1.yaml): lift over grid shifts d across the flag
   (the uniform part of the y grid moved by d; the body stays): its mean converges to the
   reference 1.119, its spread is the cut-position error.
2. The tip step: the flag's tip edge x = 0.6 lies on a grid line; moving its lower (or upper) half
   by 1e-6 into the flag leaves fluid slivers in the cells behind that half. A consistent scheme
   changes by O(1e-6); the lift changes by the amount printed (for several Nitsche variants).
3. FSI1 (cases/verify/turek_hron_fsi1.yaml, r = 1 and 2): uy_A over the same grid shifts.
4. FSI1, issue 21's variant table: uy_A for grid shifts 0, +-0.3 h, +-0.4 h and Nitsche penalties
   1/gamma = 3, 10, 30, 100, with the penalty on each cut cell's mean (the default) and pointwise.
"""
import argparse
import json
import os
import statistics
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.path.join(ROOT, "build", "bin")
CFD1 = os.path.join(ROOT, "cases", "verify", "turek_hron_cfd1.yaml")
FSI1 = os.path.join(ROOT, "cases", "verify", "turek_hron_fsi1.yaml")
STAB = "bodies.fluid.stabilisation"


def y_grid(r, d):
    return (f"bodies.fluid.grid.y=[{{to: {0.1 + d}, cells: {int(10 * r)}, grading: 0.25}}, "
            f"{{to: {0.3 + d}, cells: {int(32 * r)}}}, {{to: 0.41, cells: {int(10 * r)}, grading: 4}}]")


def fluid(out, sets):
    cmd = [os.path.join(BIN, "fluid_solver"), CFD1, "--out", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, capture_output=True)
    return json.load(open(os.path.join(out, "summary.json")))["metrics"]


def tip(lower, upper):
    """The flag polygon with the lower and upper halves of its tip edge at these x."""
    return (f"bodies.fluid.embedded=[{{name: cylinder, circle: {{centre: [0.2, 0.2], radius: 0.05, "
            f"segments: 512}}}}, {{name: flag, polygon: [[0.23, 0.19], [{lower}, 0.19], [{lower}, 0.2], "
            f"[{upper}, 0.2], [{upper}, 0.21], [0.23, 0.21]]}}]")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="only r = 1")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "bench_cut_sensitivity"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    out = os.path.join(a.out, "run")
    grids = [1] if a.quick else [1, 2]

    print("1. CFD1 lift over grid shifts d (reference 1.119)")
    print("| r | shifts | lift mean | sd | min | max | flag lift sd |")
    print("|---|---|---|---|---|---|---|")
    for r in grids:
        h = 0.00625 / r
        shifts = [k * 0.1 * h for k in range(10)] if r == 1 else [k * 0.2 * h for k in range(5)]
        m = [fluid(out, [f"parameters.r={r}", y_grid(r, d)]) for d in shifts]
        lift = [x["lift"] for x in m]
        print(f"| {r} | {len(shifts)} | {statistics.mean(lift):.5f} | {statistics.stdev(lift):.5f} "
              f"| {min(lift):.5f} | {max(lift):.5f} | {statistics.stdev([x['flag_lift'] for x in m]):.5f} |")

    print("\n2. Tip step: lift with the lower / upper half of the tip edge 1e-6 inside the flag")
    print("| r | Nitsche | aligned | lower half in | upper half in | half difference |")
    print("|---|---|---|---|---|---|")
    variants = [("skew, 1/gamma = 10", []), ("skew, 1/gamma = 30", [f"{STAB}.nitsche=30"]),
                ("symmetric, 1/gamma = 30", [f"{STAB}.nitsche=30", f"{STAB}.nitsche_variant=symmetric"]),
                ("symmetric, 1/gamma = 100", [f"{STAB}.nitsche=100", f"{STAB}.nitsche_variant=symmetric"])]
    for r in grids:
        for name, sets in variants:
            base = [f"parameters.r={r}"] + sets
            l0 = fluid(out, base + [tip(0.6, 0.6)])["lift"]
            lo = fluid(out, base + [tip(0.599999, 0.600001)])["lift"]
            up = fluid(out, base + [tip(0.600001, 0.599999)])["lift"]
            print(f"| {r} | {name} | {l0:.5f} | {lo:.5f} | {up:.5f} | {0.5 * (up - lo) / l0 * 100:.2f} % |")

    print("\n3. FSI1 over grid shifts (reference uy_A 8.209e-4, lift 0.7638)")
    print("| r | d / h | iterations | uy_A | lift |")
    print("|---|---|---|---|---|")
    for r in grids:
        h = 0.00625 / r
        for k in [0, 2, 4, 6, 8]:
            run = os.path.join(a.out, f"fsi1_r{r}_shift{k}")
            subprocess.run([os.path.join(BIN, "orchestrator"), "run", FSI1, "--out", run, "--force", "--set", f"parameters.r={r}",
                            "--set", y_grid(r, 0.1 * k * h)], capture_output=True)
            s = json.load(open(os.path.join(run, "summary.json")))
            m = s["metrics"]
            print(f"| {r} | {0.1 * k:.1f} | {s['coupling']['iterations_mean']:g} | {m['uy_A']:.4e} | {m['lift']:.5f} |")

    print("\n4. FSI1 variants: uy_A error (reference 8.209e-4) over grid shifts d and penalties 1/gamma")
    for r in grids:
        h = 0.00625 / r
        for where in ("mean", "pointwise"):
            print(f"\nr = {r}, nitsche_penalty: {where}\n")
            print("| 1/gamma | d = 0 | +0.3 h | -0.3 h | +0.4 h | -0.4 h |")
            print("|---|---|---|---|---|---|")
            errors = []
            for pen in (3, 10, 30, 100):
                row = []
                for k in (0, 0.3, -0.3, 0.4, -0.4):
                    run = os.path.join(a.out, f"fsi1_r{r}_{where}_{pen}_{k}")
                    subprocess.run([os.path.join(BIN, "orchestrator"), "run", FSI1, "--out", run, "--force",
                                    "--set", f"parameters.r={r}", "--set", y_grid(r, k * h),
                                    "--set", f"{STAB}.nitsche={pen}", "--set", f"{STAB}.nitsche_penalty={where}"],
                                   capture_output=True)
                    e = json.load(open(os.path.join(run, "summary.json")))["metrics"]["uy_A"] / 8.209e-4 - 1
                    errors.append(e)
                    row.append(f"{100 * e:+.1f} %")
                print(f"| {pen} | " + " | ".join(row) + " |")
            print(f"\nrange {100 * min(errors):+.1f} % ... {100 * max(errors):+.1f} %")


if __name__ == "__main__":
    main()
