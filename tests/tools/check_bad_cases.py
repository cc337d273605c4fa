#!/usr/bin/env python3
"""Table-driven test of bad case files: every FOLDER/*.yaml starts with a line
'# expect: REGEX'; `orchestrator validate FILE` must exit 2 and print a message matching it
(with the file name and, for a problem at a place in the file, the line).

  check_bad_cases.py ORCHESTRATOR FOLDER
"""
import glob
import os
import re
import subprocess
import sys


def main():
    orchestrator, folder = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(folder, "*.yaml")))
    failures = 0
    for path in files:
        first = open(path).readline()
        if not first.startswith("# expect: "):
            print(f"FAIL {path}: no '# expect:' line")
            failures += 1
            continue
        regex = first[len("# expect: "):].strip()
        p = subprocess.run([orchestrator, "validate", path], capture_output=True, text=True, timeout=60)
        msg = p.stdout + p.stderr
        ok = p.returncode == 2 and re.search(regex, msg, re.S) and os.path.basename(path) in msg
        print(f"{'ok  ' if ok else 'FAIL'} {os.path.basename(path)}: {msg.strip().splitlines()[0] if msg.strip() else '(no output)'}")
        if not ok:
            print(f"     exit {p.returncode}, expected 2 and /{regex}/\n     {msg}")
            failures += 1
    print(f"{len(files) - failures} of {len(files)} bad cases rejected with the expected message")
    if len(files) < 20:
        print("FAIL: fewer than 20 bad cases")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
