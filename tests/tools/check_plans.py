#!/usr/bin/env python3
"""The orchestrator starts only what a scene needs: for every FOLDER/*.yaml with a line
'# expect-participants: name=program,...', `orchestrator plan FILE` must list exactly those.

  check_plans.py ORCHESTRATOR FOLDER
"""
import glob
import json
import os
import subprocess
import sys

failures = 0
files = sorted(glob.glob(os.path.join(sys.argv[2], "*.yaml")))
for path in files:
    line = next(l for l in open(path) if l.startswith("# expect-participants: "))
    expected = [tuple(x.split("=")) for x in line.split(": ", 1)[1].strip().split(",")]
    p = subprocess.run([sys.argv[1], "plan", path], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        print(f"FAIL {path}: exit {p.returncode}\n{p.stderr}")
        failures += 1
        continue
    got = [(q["name"], q["executable"]) for q in json.loads(p.stdout)["participants"]]
    ok = got == expected
    failures += not ok
    print(f"{'ok  ' if ok else 'FAIL'} {os.path.basename(path)}: {got}" + ("" if ok else f", expected {expected}"))
sys.exit(1 if failures or not files else 0)
