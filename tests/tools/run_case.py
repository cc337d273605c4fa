#!/usr/bin/env python3
"""Runs a case with a solver executable, checks the run directory contract and asserts metrics.

  run_case.py --solver BIN --case CASE.yaml --out DIR [--set k=v]... [--expect "EXPR"]...

Each --expect is a Python expression over the metric names of summary.json (and m, the dict of
them all; e.g.
"l2_rate >= 1.9"); abs, min, max are available. Every XDMF file in DIR/results is checked against
its HDF5 file: each dataset it names must exist with the shape it states.
"""
import argparse
import glob
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py


def check_xdmf(path):
    """Returns a list of problems with one XDMF file."""
    problems = []
    folder = os.path.dirname(path)
    root = ET.parse(path).getroot()
    items = root.iter("DataItem")
    count = 0
    for item in items:
        if item.get("Format") != "HDF":
            continue
        count += 1
        ref = item.text.strip()
        fname, dset = ref.split(":", 1)
        dims = tuple(int(d) for d in item.get("Dimensions").split())
        h5path = os.path.join(folder, fname)
        if not os.path.exists(h5path):
            problems.append(f"{path}: {fname} does not exist")
            continue
        with h5py.File(h5path, "r") as f:
            if dset not in f:
                problems.append(f"{path}: dataset {dset} missing in {fname}")
            elif tuple(f[dset].shape) != dims:
                problems.append(f"{path}: {dset} has shape {f[dset].shape}, XDMF says {dims}")
    if count == 0:
        problems.append(f"{path}: names no HDF5 dataset")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--solver", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--expect", action="append", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    cmd = [a.solver, a.case, "--out", a.out, "--quiet"]
    for s in a.set:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    failures = []
    if proc.returncode != 0:
        failures.append(f"solver exited with {proc.returncode}")
    summary_path = os.path.join(a.out, "summary.json")
    if not os.path.exists(summary_path):
        print("FAIL: no summary.json")
        return 1
    with open(summary_path) as f:
        summary = json.load(f)
    if summary.get("status") != "ok":
        failures.append(f"status is {summary.get('status')}: {summary.get('reason')}")
    for required in ["wall_s", "steps", "participants", "coupling", "metrics"]:
        if required not in summary:
            failures.append(f"summary.json lacks '{required}'")
    logs = glob.glob(os.path.join(a.out, "logs", "*.log"))
    if not logs or all(os.path.getsize(p) == 0 for p in logs):
        failures.append("no log in logs/")
    if not os.path.exists(os.path.join(a.out, "case.yaml")):
        failures.append("no case.yaml (the resolved case)")
    xdmfs = glob.glob(os.path.join(a.out, "results", "*.xdmf"))
    if not xdmfs:
        failures.append("no results/*.xdmf")
    for x in xdmfs:
        failures += check_xdmf(x)
    metrics = summary.get("metrics", {})
    print("metrics:")
    for k in sorted(metrics):
        print(f"  {k} = {metrics[k]}")
    env = {"abs": abs, "min": min, "max": max, "math": math, "m": metrics}  # m: all metrics, for expressions over many
    for e in a.expect:
        try:
            ok = eval(e, env, dict(metrics))
        except Exception as ex:  # a missing metric or a None value
            failures.append(f"cannot evaluate '{e}': {ex}")
            continue
        print(f"  {'ok  ' if ok else 'FAIL'} {e}")
        if not ok:
            failures.append(f"expectation failed: {e}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
