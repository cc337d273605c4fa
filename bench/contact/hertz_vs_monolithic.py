#!/usr/bin/env python3
"""Wall time and iterations of the partitioned Hertz run (two solid_solver participants and the
contact broker, IQN-ILS) against the in-process monolithic semi-smooth Newton.

  hertz_vs_monolithic.py [--build build] [--out runs/hertz_bench]
"""
import json
import os
import subprocess
import sys
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
build = sys.argv[sys.argv.index("--build") + 1] if "--build" in sys.argv else os.path.join(REPO, "build")
out = sys.argv[sys.argv.index("--out") + 1] if "--out" in sys.argv else os.path.join(REPO, "runs", "hertz_bench")
case = os.path.join(REPO, "cases", "verify", "hertz.yaml")
t0 = time.time()
subprocess.run([f"{build}/bin/orchestrator", "run", case, "--out", f"{out}/partitioned", "--force"], check=True,
               capture_output=True)
tp = time.time() - t0
t0 = time.time()
subprocess.run([f"{build}/bin/contact_monolithic", case, "--out", f"{out}/monolithic"], check=True,
               capture_output=True)
tm = time.time() - t0
sp = json.load(open(f"{out}/partitioned/summary.json"))
sm = json.load(open(f"{out}/monolithic/summary.json"))
print(f"{'':14} {'wall s':>8} {'iterations per window':>24}")
print(f"{'partitioned':14} {tp:8.2f} {str(json.load(open(f'{out}/partitioned/reports/contact.json'))['iterations']):>24}")
print(f"{'monolithic':14} {tm:8.2f} {str(sm['newton_iterations']):>24}")
print(f"contact force: partitioned {sp['metrics']['touch_force']:.9g}, monolithic {sm['metrics']['touch_force']:.9g}")
