#!/usr/bin/env python3
"""Contact, partitioned = monolithic, window by window: the partitioned run of a two-body contact
case (solids, or a poro layer as the slave: wet contact, issue 23 verification 4) against the
in-process monolithic Newton over both bodies and the multipliers (contact_monolithic; with a
layer, the pore-pressure offset and the closed facets).

  check_contact_monolithic.py ORCHESTRATOR CONTACT_MONOLITHIC CASE OUT [--max-diff 1e-6] [--set k=v]...

The monolithic run steps to the partitioned run's window ends (a window cut back there is two
steps here as well). Compares every window: the contact force, the pore-pressure offset (mean over the active nodes)
and the effective force, each relative to its largest value over the run, and the active nodes;
at the end the multipliers per slave node relative to their peak. Fails above --max-diff.
"""
import csv
import os
import shutil
import subprocess
import sys


def rows(path):
    return [dict((k, float(v)) for k, v in r.items()) for r in csv.DictReader(open(path))]


def main():
    orch, mono, case, out = sys.argv[1:5]
    max_diff = float(sys.argv[sys.argv.index("--max-diff") + 1]) if "--max-diff" in sys.argv else 1e-6
    sets = []
    for i, a in enumerate(sys.argv):
        if a == "--set":
            sets += ["--set", sys.argv[i + 1]]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    # The partitioned run first: the monolithic one steps to its window ends (cut-backs alike).
    for cmd in ([orch, "run", case, "--out", f"{out}/partitioned", "--force"] + sets,
                [mono, case, "--out", f"{out}/monolithic", "--windows", f"{out}/partitioned/coupling_windows.csv"] + sets):
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode:
            print(p.stdout[-3000:], p.stderr[-2000:])
            print("FAIL:", " ".join(cmd[:2]), "exited with", p.returncode)
            return 1
    mono_series = rows(f"{out}/monolithic/contact_monitors.csv")
    part_series = {round(r["t"], 9): r for r in rows(f"{out}/partitioned/contact_monitors.csv")}
    failures = []
    worst = {}
    for name in ["touch_force", "touch_pore_offset", "touch_effective_force"]:
        scale = max(abs(r[name]) for r in mono_series) or 1.0
        diffs = []
        for m in mono_series:
            p = part_series.get(round(m["t"], 9))
            if p is None:
                failures.append(f"the partitioned run has no window ending at t = {m['t']}")
                break
            diffs.append(abs(p[name] - m[name]) / scale)
        worst[name] = max(diffs) if diffs else float("nan")
    active_differs = [m["t"] for m in mono_series
                      if round(m["t"], 9) in part_series and part_series[round(m["t"], 9)]["touch_active_nodes"] != m["touch_active_nodes"]]
    final_m = rows(f"{out}/monolithic/contact_touch.csv")
    final_p = rows(f"{out}/partitioned/contact_touch.csv")
    peak = max(abs(r["lambda"]) for r in final_m) or 1.0
    worst["final lambda per node"] = max(abs(a["lambda"] - b["lambda"]) for a, b in zip(final_m, final_p)) / peak
    print(f"{len(mono_series)} steps; active nodes at the end: {mono_series[-1]['touch_active_nodes']:.0f}")
    for k, v in worst.items():
        print(f"  {k:24} max relative difference {v:.3e}")
        if not v <= max_diff:
            failures.append(f"{k} differs by {v:.3e} (> {max_diff:g})")
    if active_differs:
        failures.append(f"the active nodes differ at t = {active_differs[:5]}")
    if not any(m["touch_active_nodes"] > 0 for m in mono_series):
        failures.append("no contact in the monolithic run: nothing was compared")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
