#!/usr/bin/env python3
"""The paper's leakage test, coarse: the coupled four-participant scene against the 1D reduction of
the squeezed layer (docs/poro.md), computed by the layer-alone case at the same levels.

  check_leakage.py ORCHESTRATOR COUPLED_CASE ALONE_CASE OUT --levels N --max-1d-error E
                   [--max-alone-diff A] [--max-reservoir-dp D] [--set k=v]... [--set-alone k=v]...

Asserts per stress level |leak - leak_1d| / leak_1d <= E and |leak - leak_alone| / leak_alone
<= A for the coupled run, the largest
pressure drop inside a reservoir over p_in <= D (the paper: "no observable pressure gradient in
the fluid domain"), the leak falling as the stress rises, and the plots the case asks for.
"""
import argparse
import csv
import glob
import json
import os
import shutil
import subprocess
import sys


def run(orch, case, out, sets):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [orch, "run", case, "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    print(p.stdout[-2500:], p.stderr[-1500:])
    if p.returncode != 0:
        sys.exit(f"FAIL: {case} exited with {p.returncode}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    if summary.get("status") != "ok":
        sys.exit(f"FAIL: {case}: status {summary.get('status')}")
    return summary


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("coupled")
    ap.add_argument("alone")
    ap.add_argument("out")
    ap.add_argument("--levels", type=int, required=True)
    ap.add_argument("--max-1d-error", type=float, required=True)
    ap.add_argument("--max-reservoir-dp", type=float, default=0.01)
    ap.add_argument("--max-alone-diff", type=float, default=1.0)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--set-alone", action="append", default=[])
    a = ap.parse_args()

    alone = run(a.orchestrator, a.alone, os.path.join(a.out, "alone"), a.set_alone)
    curves = glob.glob(os.path.join(a.out, "alone", "*leak_curve.csv"))
    if not curves:
        sys.exit("FAIL: the layer-alone run wrote no leak_curve.csv")
    with open(curves[0]) as f:
        reduced = {round(float(r["t"]), 6): float(r["leak_rate_1d"]) for r in csv.DictReader(f)}
    coupled = run(a.orchestrator, a.coupled, os.path.join(a.out, "coupled"), a.set)
    m = coupled["metrics"]
    levels, leak = m["stress_levels_kPa"][: a.levels], m["stationary_leak"][: a.levels]
    times = sorted(reduced)[: a.levels]
    failures = []
    print(f"{'level kPa':>10} {'coupled':>10} {'alone':>10} {'1D':>10} {'coupled/1D-1':>13}")
    for k, (s, q, t) in enumerate(zip(levels, leak, times)):
        q1 = reduced[t] * 1e6  # the monitors scale the leak to mm^2/s
        qa = alone["metrics"]["stationary_leak"][k]
        e = abs(q - q1) / abs(q1)
        print(f"{s:10.1f} {q:10.4f} {qa:10.4f} {q1:10.4f} {q / q1 - 1:13.4%}")
        if not e <= a.max_1d_error:
            failures.append(f"level {s} kPa: leak {q:.5g} vs 1D {q1:.5g} ({e:.3%} > {a.max_1d_error:.3%})")
        if not abs(q - qa) <= a.max_alone_diff * abs(qa):
            failures.append(f"level {s} kPa: leak {q:.5g} vs the layer alone {qa:.5g} (> {a.max_alone_diff:.3%})")
    for k in range(1, len(leak)):
        if not leak[k] < leak[k - 1]:
            failures.append(f"the leak does not fall from level {levels[k - 1]} to {levels[k]} kPa")
    dp = m["reservoir_dp_rel_max"]
    print(f"reservoir_dp_rel_max = {dp:.3e}")
    if not dp <= a.max_reservoir_dp:
        failures.append(f"reservoir pressure drop {dp:.3e} of p_in > {a.max_reservoir_dp}")
    for png in ("stationary_leak.png", "layer_fields_t6.png", "layer_leak_rate.png"):
        if not os.path.exists(os.path.join(a.out, "coupled", "plots", png)):
            failures.append(f"plot {png} missing")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
