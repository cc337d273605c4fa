#!/usr/bin/env python3
"""A coupled run continued from its restart states gives the uninterrupted run's results.

  check_restart_equal.py ORCHESTRATOR CASE OUT --t1 T1 --t2 T2 --monitor PARTICIPANT:NAME
                         [--monitor ...] [--rtol R] [--set k=v]...

Runs CASE to T2 straight, to T1 (restart states every window), then from there to T2. Every
participant must have written its state; the restarted run starts at T1; every monitored value
at every time both runs have agrees to R relative to the largest |value| of the series.
"""
import argparse
import os
import shutil
import sys

from check_restart import monitor as series, run


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--t2", type=float, required=True)
    ap.add_argument("--monitor", action="append", required=True)
    ap.add_argument("--participants", required=True, help="comma-separated: each must write a state")
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    d = lambda n: os.path.join(a.out, n)  # noqa: E731
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    sets = a.set + ["output.checkpoint_every=1"]
    straight = run(a.orchestrator, a.case, d("straight"), sets + [f"time.end={a.t2}"])
    first = run(a.orchestrator, a.case, d("first"), sets + [f"time.end={a.t1}"])
    expect(straight.returncode == 0 and first.returncode == 0, "the straight run and the first part run")
    ck = d("first/checkpoint")
    names = set(os.listdir(ck)) if os.path.isdir(ck) else set()
    for p in a.participants.split(","):
        expect(f"{p}.state" in names, f"participant '{p}' wrote its restart state")
    second = run(a.orchestrator, a.case, d("second"), sets + [f"time.end={a.t2}"], d("first"))
    expect(second.returncode == 0 and f"restarting at t = {a.t1:g}" in second.stdout,
           f"the restarted run runs from t = {a.t1:g}")
    if fails:
        sys.exit(1)
    for m in a.monitor:
        participant, name = m.split(":")
        ref, got = series(d("straight"), name, participant), series(d("second"), name, participant)
        common = sorted(t for t in got if t in ref)
        scale = max(abs(v) for v in ref.values()) or 1.0
        worst = max(abs(got[t] - ref[t]) for t in common) / scale if common else float("inf")
        expect(len(common) > 0 and min(common) > a.t1 and worst <= a.rtol,
               f"{participant}.{name} at {len(common)} times after t = {a.t1:g}: largest difference "
               f"{worst:.2e} of its range (limit {a.rtol:g})")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
