#!/usr/bin/env python3
"""Failure handling of `orchestrator run`: a participant killed mid-run, Ctrl-C, a hang-up, or the
orchestrator itself killed.

  check_orchestrator_failure.py ORCHESTRATOR CASE OUT --kill NAME | --interrupt | --hangup | --kill-orchestrator

Checks: the orchestrator exits non-zero (1, or 130 for an interrupt or hang-up) within 10 s,
stopping the others; summary.json says failed and names the participant (or says interrupted);
every participant process is gone (when the orchestrator is killed: within 5 s, by their
parent-death signal); the HDF5 written so far opens and holds the last written step.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET
import time

import h5py


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except FileNotFoundError:
        return False


def main():
    orch, case, out, mode = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    victim = sys.argv[5] if mode == "--kill" else None
    killed_orchestrator = mode == "--kill-orchestrator"
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([orch, "run", case, "--out", out, "--force", "--set", "time.end=60"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 60
    participants = None
    while time.time() < deadline:
        try:
            participants = json.load(open(os.path.join(out, "participants.json")))
            windows = sum('"kind": "window"' in l for l in open(os.path.join(out, "progress.jsonl")))
            if windows >= 20:
                break
        except (FileNotFoundError, ValueError):
            pass
        time.sleep(0.05)
    else:
        p.kill()
        print("FAIL: the run did not start")
        return 1
    t0 = time.time()
    if victim:
        pid = next(x["pid"] for x in participants if x["name"] == victim)
        os.kill(pid, signal.SIGKILL)
    elif killed_orchestrator:
        p.send_signal(signal.SIGKILL)
    else:
        p.send_signal(signal.SIGHUP if mode == "--hangup" else signal.SIGINT)
    try:
        text, _ = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        print("FAIL: the orchestrator did not stop")
        return 1
    took = time.time() - t0
    print(text[-2000:])
    failures = []
    if killed_orchestrator:
        # Nobody is left to stop the participants in order: their parent-death signal does.
        until = time.time() + 5
        while time.time() < until and any(alive(x["pid"]) for x in participants):
            time.sleep(0.05)
        left = [x["name"] for x in participants if alive(x["pid"])]
        if left:
            failures.append(f"participants still running 5 s after the orchestrator died: {left}")
            for x in participants:
                if alive(x["pid"]):
                    os.kill(x["pid"], signal.SIGKILL)
        s = json.load(open(os.path.join(out, "summary.json")))
        if s.get("status") != "interrupted":
            failures.append(f"summary status {s.get('status')}, expected interrupted")
        print(f"participants gone {time.time() - t0:.2f} s after the orchestrator was killed; summary: "
              f"{s.get('status')}: {s.get('reason')}")
        for f in failures:
            print("FAIL:", f)
        return 1 if failures else 0
    want = 1 if victim else 130
    if p.returncode != want:
        failures.append(f"exit code {p.returncode}, expected {want}")
    if took > 10:
        failures.append(f"stopping took {took:.1f} s")
    s = json.load(open(os.path.join(out, "summary.json")))
    status = "failed" if victim else "interrupted"
    if s.get("status") != status:
        failures.append(f"summary status {s.get('status')}, expected {status}")
    named = victim or "orchestrator"
    if s.get("failed_participant") != named:
        failures.append(f"failed_participant {s.get('failed_participant')}, expected {named}")
    if victim and (victim not in s.get("reason", "") or not s.get("last_log_lines") is not None):
        failures.append(f"reason does not name {victim}: {s.get('reason')}")
    if not victim and "interrupted" not in s.get("reason", ""):
        failures.append(f"reason: {s.get('reason')}")
    left = [x["name"] for x in participants if alive(x["pid"])]
    if left:
        failures.append(f"participants still running: {left}")
    # What was computed before the stop is kept (issue 25, item 9): the monitors' last values.
    if not s.get("metrics"):
        failures.append("the summary kept no metrics of what was computed")
    else:
        print(f"summary keeps {len(s['metrics'])} metrics; skipped: {s.get('metrics_skipped', [])}")
    # Every step the XDMF index lists is readable (a step being written when the process was
    # killed is not listed, and not named step_N in the HDF5 file either).
    h5 = os.path.join(out, "results", "fluid.h5")
    listed = [g for g in ET.parse(os.path.join(out, "results", "fluid.xdmf")).getroot().iter("Grid")
              if g.find("Time") is not None]
    with h5py.File(h5, "r") as f:
        steps = sorted(k for k in f if k.startswith("step_"))
        # killed between the HDF5 step and its XDMF entry, the file may hold one step more
        if len(steps) not in (len(listed), len(listed) + 1):
            failures.append(f"{len(steps)} steps in {h5}, {len(listed)} in its XDMF")
        for g in listed:  # every listed step reads
            for item in g.iter("DataItem"):
                f[item.text.strip().split(":", 1)[1]][...]
        last = f[steps[len(listed) - 1]]["pressure"][...]
        print(f"{h5}: {len(steps)} steps readable, last pressure field has {last.size} values")
        if len(steps) < 20:
            failures.append(f"only {len(steps)} steps in {h5}")
    print(f"stopped {took:.2f} s after the {'kill' if victim else 'interrupt'}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
