#!/usr/bin/env python3
"""Runs the participants of one coupled run as separate processes, as the orchestrator will.

  run_coupled.py --out DIR [--timeout S] [--kill NAME --kill-after S] \
      --participant NAME "COMMAND ARGS" --participant NAME "COMMAND ARGS" ...
      [--expect "EXPR"]... [--expect-lost NAME]

Every participant gets the same fresh ASPERITY_RUN_ID and the project's loopback-only Cyclone DDS
configuration; its output goes to DIR/NAME.log. Without --expect-lost all must exit 0. With
--kill, that participant is SIGKILLed after the given seconds; --expect-lost NAME then requires
every other participant to exit non-zero within 10 s of the kill, naming NAME in its message.
Each --expect is a Python expression over `reports` (NAME -> the JSON of DIR/NAME.json, written by
participants given "--report DIR/NAME.json" via the {report} placeholder).
Only processes started here are ever signalled.
"""
import argparse
import json
import math
import os
import shlex
import signal
import subprocess
import sys
import time
import uuid

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--participant", nargs=2, action="append", metavar=("NAME", "COMMAND"), default=[])
    ap.add_argument("--kill")
    ap.add_argument("--kill-after", type=float, default=2.0)
    ap.add_argument("--expect", action="append", default=[])
    ap.add_argument("--expect-lost")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    env = dict(os.environ)
    env["ASPERITY_RUN_ID"] = "test-" + uuid.uuid4().hex[:12]
    env["CYCLONEDDS_URI"] = "file://" + os.path.join(REPO, "config", "cyclonedds.xml")
    env.update(OMPI_MCA_btl="self", OMPI_MCA_btl_tcp_if_include="lo", OMPI_MCA_oob_tcp_if_include="lo")
    procs, logs, started = {}, {}, time.time()
    for name, command in a.participant:
        report = os.path.join(a.out, name + ".json")
        if os.path.exists(report):
            os.remove(report)
        cmd = [c.replace("{report}", report) for c in shlex.split(command)]
        logs[name] = open(os.path.join(a.out, name + ".log"), "w")
        procs[name] = subprocess.Popen(cmd, stdout=logs[name], stderr=subprocess.STDOUT, env=env)
    exits, exit_time, killed_at = {}, {}, None
    try:
        while len(exits) < len(procs):
            now = time.time()
            if a.kill and killed_at is None and now - started >= a.kill_after:
                procs[a.kill].send_signal(signal.SIGKILL)
                killed_at = now
            for name, p in procs.items():
                if name not in exits and p.poll() is not None:
                    exits[name] = p.returncode
                    exit_time[name] = now
            if now - started > a.timeout:
                print(f"FAIL: timeout after {a.timeout} s; still running: "
                      f"{[n for n in procs if n not in exits]}")
                return 1
            time.sleep(0.05)
    finally:
        for name, p in procs.items():
            if p.poll() is None:
                p.kill()
                p.wait()
        for f in logs.values():
            f.close()
    failures = []
    for name in procs:
        text = open(os.path.join(a.out, name + ".log")).read()
        print(f"--- {name} (exit {exits[name]}) ---\n{text[-3000:]}")
    if a.expect_lost:
        for name, code in exits.items():
            if name == a.expect_lost:
                continue
            text = open(os.path.join(a.out, name + ".log")).read()
            delay = exit_time[name] - (killed_at or started)
            if code == 0:
                failures.append(f"{name} exited 0 after losing {a.expect_lost}")
            if delay > 10:
                failures.append(f"{name} took {delay:.1f} s to notice the loss (limit 10 s)")
            if f"'{a.expect_lost}'" not in text:
                failures.append(f"{name}'s message does not name '{a.expect_lost}'")
            print(f"{name}: exit {code}, {delay:.2f} s after the kill")
    else:
        for name, code in exits.items():
            if code != 0:
                failures.append(f"{name} exited with {code}")
    reports = {}
    for name in procs:
        path = os.path.join(a.out, name + ".json")
        if os.path.exists(path):
            reports[name] = json.load(open(path))
    for e in a.expect:
        try:
            ok = eval(e, {"math": math, "abs": abs, "max": max, "min": min, "all": all,
                          "sum": sum, "len": len}, {"reports": reports})
        except Exception as ex:
            failures.append(f"cannot evaluate '{e}': {ex}")
            continue
        print(f"{'ok  ' if ok else 'FAIL'} {e}")
        if not ok:
            failures.append(f"expectation failed: {e}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
