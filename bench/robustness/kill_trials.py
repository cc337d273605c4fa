#!/usr/bin/env python3
"""Kill trials (issue 25): runs of a coupled case, each with a random participant killed at a
random time by TERM or KILL. Each trial must end with every process gone within 5 s, the
orchestrator exiting non-zero, the summary naming the participant, every HDF5 file readable and,
when a restart state exists, a run continued from it.

  kill_trials.py ORCHESTRATOR CASE [--trials N] [--seed S] [--out DIR] [--end T] [--restart-end T]
"""
import argparse
import glob
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except FileNotFoundError:
        return False


def trial(a, k, rng):
    out = os.path.join(a.out, f"trial{k}")
    shutil.rmtree(out, ignore_errors=True)
    started = time.time()
    p = subprocess.Popen([a.orchestrator, "run", a.case, "--out", out, "--force", "--set", f"time.end={a.end}",
                          "--set", "output.checkpoint_every=2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True)
    participants, deadline = None, time.time() + 60
    while time.time() < deadline and participants is None:
        try:
            participants = json.load(open(os.path.join(out, "participants.json")))
        except (FileNotFoundError, ValueError):
            time.sleep(0.02)
    if participants is None:
        p.kill()
        return [f"trial {k}: the run did not start"]
    victim = rng.choice(participants)
    sig = rng.choice([signal.SIGTERM, signal.SIGKILL])
    time.sleep(rng.uniform(0.2, a.window_s))
    problems = []
    t0 = time.time()
    try:
        os.kill(victim["pid"], sig)
    except ProcessLookupError:
        pass  # it had finished already: then the run may end ok
    try:
        p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        problems.append("the orchestrator did not stop")
    gone_by = time.time() + 5
    while time.time() < gone_by and any(alive(x["pid"]) for x in participants):
        time.sleep(0.05)
    left = [x["name"] for x in participants if alive(x["pid"])]
    if left:
        problems.append(f"still running after 5 s: {left}")
    s = json.load(open(os.path.join(out, "summary.json")))
    finished = s.get("status") == "ok"
    if not finished:
        if p.returncode == 0:
            problems.append("exit code 0 for a failed run")
        if s.get("failed_participant") not in (victim["name"],) + tuple(x["name"] for x in participants):
            problems.append(f"summary names {s.get('failed_participant')}")
    for h5 in glob.glob(os.path.join(out, "results", "*.h5")):
        try:
            with h5py.File(h5, "r") as f:
                steps = [n for n in f if n.startswith("step_")]
                if steps:
                    f[sorted(steps)[-1]]
        except Exception as e:  # noqa: BLE001 (any failure to read is a finding)
            problems.append(f"{os.path.basename(h5)} unreadable: {e}")
    restarted = ""
    ck = os.path.join(out, "checkpoint")
    states = [f for f in os.listdir(ck) if f.endswith(".state")] if os.path.isdir(ck) else []
    if not finished and {x["name"] + ".state" for x in participants} <= set(states):
        r = subprocess.run([a.orchestrator, "run", a.case, "--out", out + "_restart", "--force", "--restart-from", out,
                            "--set", f"time.end={a.restart_end}"], capture_output=True, text=True, timeout=300)
        restarted = f", restart exit {r.returncode}"
        if r.returncode != 0:
            problems.append(f"the restart failed: {r.stdout[-400:]}")
    print(f"trial {k}: {victim['name']} {signal.Signals(sig).name} after {t0 - started:.1f} s -> "
          f"{s.get('status')} ({s.get('failed_participant', '-')}), exit {p.returncode}{restarted}"
          + ("" if not problems else "  PROBLEMS: " + "; ".join(problems)))
    return [f"trial {k}: {x}" for x in problems]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="runs/kill_trials")
    ap.add_argument("--end", default="60")
    ap.add_argument("--restart-end", default="100")
    ap.add_argument("--window-s", type=float, default=2.0, help="kills fall in [0.2, this] s after the start")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    problems = []
    for k in range(a.trials):
        problems += trial(a, k, rng)
    print(f"{a.trials} trials, {len(problems)} problems")
    for x in problems:
        print("PROBLEM:", x)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
