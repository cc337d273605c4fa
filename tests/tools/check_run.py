#!/usr/bin/env python3
"""`orchestrator run` end to end: the run directory is complete and well formed.

  check_run.py ORCHESTRATOR CASE OUT --participants a,b [--set k=v]... [--expect EXPR]...
               [--plots a.png,b.png]

Checks exit 0, summary.json (status ok, the contract's keys, the launched participants, the
unknowns reported once), one
non-empty log per participant, the named plots, results.xdmf and every participant XDMF against
its HDF5 (each dataset exists with the stated shape). --expect: Python over `summary`.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_case import check_xdmf  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--participants", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--plots", default="")
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    cmd = [a.orchestrator, "run", a.case, "--out", a.out, "--force"]
    for s in a.set:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    print(p.stdout[-3000:], p.stderr[-2000:])
    failures = []
    if p.returncode != 0:
        failures.append(f"exit code {p.returncode}")
    summary = json.load(open(os.path.join(a.out, "summary.json")))
    for key in ["status", "wall_s", "steps", "participants", "coupling", "metrics", "dofs"]:
        if key not in summary:
            failures.append(f"summary.json lacks {key}")
    # unknowns filled, and reported once (issue 25, item 9): the participants' dofs add up to the
    # run's, and no metric repeats them under another name
    parts = summary.get("participants", {})
    part_dofs = [p.get("dofs") for p in parts.values() if isinstance(p, dict) and isinstance(p.get("dofs"), int)]
    if part_dofs and summary.get("dofs") != sum(part_dofs):
        failures.append(f"summary dofs {summary.get('dofs')} is not the participants' sum {sum(part_dofs)}")
    if not summary.get("dofs"):
        failures.append("summary.json has no unknowns (dofs)")
    # peak memory per participant (issue 26, item 3)
    for n, p in parts.items():
        if not isinstance(p, dict) or not p.get("peak_memory_mb", 0) > 0:
            failures.append(f"participant {n} has no peak_memory_mb")
    twice = [f"{n}_dofs" for n in parts if f"{n}_dofs" in summary.get("metrics", {})]
    if twice:
        failures.append(f"metrics repeat the participants' dofs: {twice}")
    if summary.get("status") != "ok":
        failures.append(f"status {summary.get('status')}: {summary.get('reason')}")
    names = a.participants.split(",")
    launched = summary.get("orchestrator", {}).get("participants_launched")
    if launched != names:
        failures.append(f"launched {launched}, expected {names}")
    for n in names:
        log = os.path.join(a.out, "logs", n + ".log")
        if not os.path.exists(log) or os.path.getsize(log) == 0:
            failures.append(f"no log {log}")
    for plot in filter(None, a.plots.split(",")):
        if not os.path.exists(os.path.join(a.out, "plots", plot)):
            failures.append(f"no plot {plot}")
    xdmfs = glob.glob(os.path.join(a.out, "results", "*.xdmf")) + [os.path.join(a.out, "results.xdmf")]
    for x in xdmfs:
        if not os.path.exists(x):
            failures.append(f"no {x}")
        else:
            failures += check_xdmf(x)
    # A coupled run tabulates every window it converged (coupling_windows.csv).
    if summary.get("coupling", {}).get("scheme", "none") != "none" and len(names) > 1:
        path = os.path.join(a.out, "coupling_windows.csv")
        rows = len(open(path).read().splitlines()) - 1 if os.path.exists(path) else -1
        if rows != summary["coupling"].get("converged_windows"):
            failures.append(f"coupling_windows.csv has {rows} windows, the summary "
                            f"{summary['coupling'].get('converged_windows')}")
    for e in a.expect:
        try:
            ok = eval(e, {"abs": abs}, {"summary": summary})
        except Exception as ex:
            ok = False
            print(f"cannot evaluate {e}: {ex}")
        print(f"{'ok  ' if ok else 'FAIL'} {e}")
        if not ok:
            failures.append(e)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
