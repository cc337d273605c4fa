#!/usr/bin/env python3
"""Fails when a generated file is out of date: compare_output.py FILE COMMAND ARGS..."""
import difflib
import subprocess
import sys

expected = open(sys.argv[1]).read()
actual = subprocess.run(sys.argv[2:], capture_output=True, text=True, check=True).stdout
if expected != actual:
    sys.stdout.writelines(difflib.unified_diff(expected.splitlines(True), actual.splitlines(True),
                                               sys.argv[1], "generated"))
    print(f"\nFAIL: {sys.argv[1]} is out of date; regenerate it with: "
          f"{' '.join(sys.argv[2:])} > {sys.argv[1]}")
    sys.exit(1)
print("ok:", sys.argv[1], "matches the schema")
