#!/usr/bin/env python3
"""`orchestrator run --restart-from`: a coupled run continued from its restart state.

  check_restart.py ORCHESTRATOR CASE OUT [--set k=v]... --t1 T1 --t2 T2 --monitor NAME
                   [--regrid k=v]... [--solid-regrid k=v]...

Runs CASE to T2 straight, and to T1 then on from there to T2. Checks: the first run wrote the
restart states (every 4 windows and after the last); the restarted run starts at T1 (its first
window ends one step later) and its MONITOR agrees with the straight run's at every time to the
coupling tolerance (1e-5 of the largest |MONITOR|). With --regrid overrides (another fluid grid)
the restart runs too, and the fluid's force (--force, a fluid monitor) in its first window is
within 1.5 % of that grid's straight run. Then the errors a user can make: no checkpoint
there, --out the same directory, a participant's state missing, a damaged state file. A run
that fails on the coupling leaves its last accepted state (restarted with max_iterations = 2,
then continued from the failed run).
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys


def run(orch, case, out, sets, restart=None):
    cmd = [orch, "run", case, "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    if restart:
        cmd += ["--restart-from", restart]
    return subprocess.run(cmd, capture_output=True, text=True)


def monitor(out, name, participant="flag"):
    with open(os.path.join(out, participant + "_monitors.csv")) as f:
        rows = list(csv.DictReader(f))
    return {round(float(r["t"]), 9): float(r[name]) for r in rows}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--regrid", action="append", default=[])
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--t2", type=float, required=True)
    ap.add_argument("--monitor", required=True)
    ap.add_argument("--solid-regrid", action="append", default=[])
    ap.add_argument("--force", default="cylinder_drag", help="fluid monitor compared after a regrid")
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    d = lambda n: os.path.join(a.out, n)  # noqa: E731
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    def expect_error(p, code, text, what):
        msg = p.stdout + p.stderr
        expect(p.returncode == code and text in msg, f"{what}: exit {p.returncode}, message: {msg.strip()[-300:]}")

    sets = a.set + ["output.checkpoint_every=4"]
    straight = run(a.orchestrator, a.case, d("straight"), sets + [f"time.end={a.t2}"])
    first = run(a.orchestrator, a.case, d("first"), sets + [f"time.end={a.t1}"])
    expect(straight.returncode == 0 and first.returncode == 0, "the straight run and the first part run")
    ck = d("first/checkpoint")
    names = sorted(os.listdir(ck)) if os.path.isdir(ck) else []
    expect(names == ["flag.previous.state", "flag.state", "fluid.previous.state", "fluid.state", "scene.json"],
           f"restart states written: {names}")
    second = run(a.orchestrator, a.case, d("second"), sets + [f"time.end={a.t2}"], d("first"))
    expect(second.returncode == 0 and f"restarting at t = {a.t1:g}" in second.stdout,
           f"the restarted run runs from t = {a.t1:g}: {second.stdout.strip()[-300:]} {second.stderr.strip()[-300:]}")
    if second.returncode == 0:
        with open(d("second/coupling_windows.csv")) as f:
            t_first = float(next(csv.DictReader(f))["t_end"])
        expect(t_first > a.t1 and t_first < a.t1 + 0.5 * (a.t2 - a.t1), f"its first window ends at {t_first:g}")
        u, v = monitor(d("straight"), a.monitor), monitor(d("second"), a.monitor)
        scale = max(abs(x) for x in u.values())
        common = sorted(set(u) & set(v))
        worst = max(abs(u[t] - v[t]) for t in common) / scale
        expect(len(common) >= 3 and worst < 1e-5,
               f"{a.monitor} of the restart against the straight run at {len(common)} times: {worst:.2e} of its largest value")
    if a.regrid:
        p = run(a.orchestrator, a.case, d("regrid"), sets + a.regrid + [f"time.end={a.t2}"], d("first"))
        fine = run(a.orchestrator, a.case, d("fine"), sets + a.regrid + [f"time.end={a.t2}"])
        expect(p.returncode == 0 and fine.returncode == 0,
               f"a restart on another fluid grid runs ({' '.join(a.regrid)}), and that grid straight")
        if p.returncode == 0 and fine.returncode == 0:
            # The interpolated flow is that grid's at once: the force on the cylinder (away from the
            # flag, whose motion carries the old grid's history) in the first window.
            c, r, f = (monitor(d(n), a.force, "fluid") for n in ("straight", "regrid", "fine"))
            t = min(r)
            err, old = abs(r[t] / f[t] - 1), abs(c[t] / f[t] - 1)
            expect(err < 0.015, f"{a.force} of the regridded restart at t = {t:g}: {err:.2%} off the new grid's "
                   f"straight run (the old grid's: {old:.2%})")
    if a.solid_regrid:
        # The flag on another mesh (its state moved onto it): the run continues, and MONITOR at the
        # end is nearer that mesh's straight run than the old mesh's straight run is.
        p = run(a.orchestrator, a.case, d("solid_regrid"), sets + a.solid_regrid + [f"time.end={a.t2}"], d("first"))
        fine = run(a.orchestrator, a.case, d("solid_fine"), sets + a.solid_regrid + [f"time.end={a.t2}"])
        expect(p.returncode == 0 and fine.returncode == 0 and "moved onto this one" in open(d("solid_regrid/logs/flag.log")).read(),
               f"a restart on another solid mesh runs ({' '.join(a.solid_regrid)}), its state moved, and that mesh straight")
        if p.returncode == 0 and fine.returncode == 0:
            c, r, f = (monitor(d(n), a.monitor) for n in ("straight", "solid_regrid", "solid_fine"))
            t = max(r)
            err, old = abs(r[t] - f[t]), abs(c[t] - f[t])
            expect(err < 0.5 * old, f"{a.monitor} at t = {t:g} after the solid regrid: {err:.3e} off the new mesh's "
                   f"straight run (the old mesh's: {old:.3e})")

    # A run that stops on a coupling failure keeps its last accepted window: restarted from the
    # first part with too few iterations allowed it fails in its first window, and a run with the
    # right settings continues from the failed one's state.
    failed = run(a.orchestrator, a.case, d("failed"), sets + [f"time.end={a.t2}", "coupling.max_iterations=2"],
                 d("first"))
    expect(failed.returncode == 1, f"a restart with max_iterations = 2 fails: exit {failed.returncode}")
    again = run(a.orchestrator, a.case, d("again"), sets + [f"time.end={a.t2}"], d("failed"))
    expect(again.returncode == 0 and f"restarting at t = {a.t1:g}" in again.stdout,
           "the failed run left its last accepted state, and a run continues from it")

    # What a user can get wrong.
    end = [f"time.end={a.t2}"]
    expect_error(run(a.orchestrator, a.case, d("e1"), sets + end, d("nowhere")), 2, "no checkpoint/ directory there",
                 "restart from a directory without checkpoint")
    expect_error(run(a.orchestrator, a.case, d("first"), sets + end, d("first")), 2, "are the same directory",
                 "restart into the directory it reads")
    shutil.copytree(d("first"), d("partial"))
    for n in ("flag.state", "flag.previous.state"):
        os.remove(d("partial/checkpoint/" + n))
    expect_error(run(a.orchestrator, a.case, d("e2"), sets + end, d("partial")), 2, "no state of participant 'flag'",
                 "restart with a participant's state missing")
    shutil.copytree(d("first"), d("damaged"))
    for n in ("fluid.state", "fluid.previous.state"):
        with open(d("damaged/checkpoint/" + n), "r+b") as f:
            f.truncate(100)
    expect_error(run(a.orchestrator, a.case, d("e3"), sets + end, d("damaged")), 2, "is truncated",
                 "restart from a damaged state file")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
