#!/usr/bin/env python3
"""Runs a command that must fail cleanly: the given exit code (not a crash) and a message that
matches a regular expression (searched in stdout + stderr, across lines).

  expect_failure.py --exit CODE --regex REGEX -- COMMAND ARGS...
"""
import argparse
import re
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exit", type=int, required=True)
    ap.add_argument("--regex", required=True)
    ap.add_argument("command", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.command[1:] if a.command and a.command[0] == "--" else a.command
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    print(out)
    if proc.returncode < 0:
        print(f"FAIL: crashed with signal {-proc.returncode}")
        return 1
    if proc.returncode != a.exit:
        print(f"FAIL: exit code {proc.returncode}, expected {a.exit}")
        return 1
    if not re.search(a.regex, out, re.S):
        print(f"FAIL: message does not match /{a.regex}/")
        return 1
    print("ok: exit", proc.returncode, "and the expected message")
    return 0


if __name__ == "__main__":
    sys.exit(main())
