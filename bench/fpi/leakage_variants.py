#!/usr/bin/env python3
"""The leakage test three ways: the coupled scene (S2 elastic), S2 rigid (not simulated) and the
layer alone with the loads applied directly; stationary leak per level, the differences, the
wall time and the coupling iterations of each. Prints a Markdown table (docs/paper-scenes.md).

  bench/fpi/leakage_variants.py [OUT=/tmp/asperity_leakage]
"""
import json
import os
import shutil
import subprocess
import sys
import time

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = sys.argv[1] if len(sys.argv) > 1 else "/tmp/asperity_leakage"
orch = os.path.join(root, "build", "bin", "orchestrator")
cases = {"coupled": "leakage.yaml", "rigid_base": "leakage_rigid_base.yaml", "layer_alone": "leakage_layer_alone.yaml"}
results = {}
for name, case in cases.items():
    run = os.path.join(out, name)
    shutil.rmtree(run, ignore_errors=True)
    t0 = time.time()
    p = subprocess.run([orch, "run", os.path.join(root, "cases", "paper", case), "--out", run, "--force"],
                       capture_output=True, text=True)
    wall = time.time() - t0
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    results[name] = (s, wall)
    print(f"{name}: {s['status']} in {wall:.0f} s", flush=True)
levels = results["coupled"][0]["metrics"]["stress_levels_kPa"]
print("\n| solid stress [kPa] | coupled | S2 rigid | change | layer alone | change |")
print("|---|---|---|---|---|---|")
for k, lv in enumerate(levels):
    q = [results[n][0]["metrics"]["stationary_leak"][k] for n in cases]
    print(f"| {lv:g} | {q[0]:.4f} | {q[1]:.4f} | {q[1] / q[0] - 1:+.3%} | {q[2]:.4f} | {q[2] / q[0] - 1:+.2%} |")
print("\n| variant | wall [s] | coupling iterations (mean / max) |")
print("|---|---|---|")
for n in cases:
    s, wall = results[n]
    c = s.get("coupling", {})
    print(f"| {n} | {wall:.0f} | {c.get('iterations_mean', '-')} / {c.get('iterations_max', '-')} |")
