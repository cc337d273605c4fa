#!/usr/bin/python3
"""Run time against error for partitioned FSI (Turek & Hron 2006), through `orchestrator run`.

  bench/fsi/run_fsi.py [--quick] [--long] [--out DIR]

FSI1 (steady) on three grids and the FSI3 start-up (the first 0.5 s) on two: wall time, the share
of each participant and of the coupling overhead (wall time minus the solves), iterations per
window, and the error of uy_A (FSI1: against 8.209e-4; FSI3 start-up: against the finest run,
there is no published start-up value). --long adds the periodic FSI3 and FSI2 states (hours).
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
ORCH = os.path.join(ROOT, "build", "bin", "orchestrator")


def run(case, out, sets):
    cmd = [ORCH, "run", os.path.join(ROOT, "cases", "verify", case), "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    s = json.load(open(os.path.join(out, "summary.json")))
    if p.returncode != 0:
        print(f"  {case} {sets}: FAILED: {s.get('reason')}")
    return s


def shares(s):
    c = s["coupling"]
    wall = c.get("wall_s") or 1
    sol = c.get("solve_s", {})
    return (100 * sol.get("fluid", 0) / wall, 100 * sol.get("flag", 0) / wall, 100 * c.get("overhead_share", 0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="only the two coarser grids")
    ap.add_argument("--long", action="store_true", help="also the periodic FSI3 and FSI2 states")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "bench_fsi"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    print("FSI1 (steady, Re = 20): reference ux_A 2.27e-5, uy_A 8.209e-4, drag 14.295, lift 0.7638")
    print("| r | fluid unknowns | flag cells | wall [s] | fluid % | flag % | overhead % | iterations "
          "| ux_A | uy_A (err) | drag (err) | lift (err) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in ([0.5, 1] if a.quick else [0.5, 1, 2]):
        s = run("turek_hron_fsi1.yaml", os.path.join(a.out, f"fsi1_r{r}"), [f"parameters.r={r}"])
        if s.get("status") != "ok":
            continue
        m, f = s["metrics"], shares(s)
        print(f"| {r} | {m['fluid_dofs']:.0f} | {280 * r:.0f} x {16 * r:.0f} | {s['wall_s']:.1f} | {f[0]:.1f} "
              f"| {f[1]:.1f} | {f[2]:.2f} | {s['coupling']['iterations_mean']:g} | {m['ux_A']:.4e} "
              f"| {m['uy_A']:.4e} ({100 * m['uy_A_rel_error']:.1f} %) | {m['drag']:.4f} "
              f"({100 * m['drag_rel_error']:.2f} %) | {m['lift']:.4f} ({100 * m['lift_rel_error']:.1f} %) |")

    print("\nFSI3 start-up (rho_s / rho_f = 1, Re = 200), t in [0, 0.5], IQN-ILS to 1e-6")
    print("| r | dt | fluid unknowns | windows | wall [s] | fluid % | flag % | overhead % "
          "| iterations mean / max | uy_A(0.5) | difference to the finest |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    runs = [(0.5, 0.01), (0.5, 0.005)] if a.quick else [(0.5, 0.01), (0.5, 0.005), (1, 0.005)]
    rows = []
    for r, dt in runs:
        s = run("turek_hron_fsi3.yaml", os.path.join(a.out, f"fsi3_r{r}_dt{dt}"),
                [f"parameters.r={r}", f"parameters.dt={dt}"])
        if s.get("status") == "ok":
            rows.append((r, dt, s))
    if rows:
        ref = rows[-1][2]["metrics"]["uy_A"]
        for r, dt, s in rows:
            m, f, c = s["metrics"], shares(s), s["coupling"]
            print(f"| {r} | {dt} | {m['fluid_dofs']:.0f} | {c['converged_windows']} | {s['wall_s']:.1f} "
                  f"| {f[0]:.1f} | {f[1]:.1f} | {f[2]:.2f} | {c['iterations_mean']:.2f} / {c['iterations_max']} "
                  f"| {m['uy_A']:.4e} | {abs(m['uy_A'] / ref - 1):.2e} |")

    if a.long:
        print("\nPeriodic states (uy_A amplitude and frequency over the last seconds)")
        for case, ref_amp, ref_f, sets in [
                ("turek_hron_fsi3.yaml", 34.38e-3, 5.3, ["parameters.r=0.5", "time.end=6", "parameters.t_periodic=5"]),
                # FSI2's flutter grows from round-off by ~1.5x per second: it saturates near t = 17
                ("turek_hron_fsi2.yaml", 80.6e-3, 2.0, ["parameters.r=0.5", "time.end=25", "parameters.t_periodic=21"])]:
            s = run(case, os.path.join(a.out, "long_" + case[:-5]), sets)
            if s.get("status") != "ok":
                continue
            m = s["metrics"]
            amp, freq = m["uy_A_amplitude"], 1 / m["uy_A_period"]
            print(f"  {case}: amplitude {amp:.4e} ({100 * abs(amp / ref_amp - 1):.1f} %), frequency "
                  f"{freq:.3f} Hz ({100 * abs(freq / ref_f - 1):.1f} %), wall {s['wall_s'] / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
