"""A restart from a run of another scene is refused, naming what differs; compatible changes run
(issue 25, item 5).

  check_restart_fingerprint.py ORCHESTRATOR CASE OUT
"""
import os
import shutil
import subprocess
import sys

orch, case, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
failures = []


def run(name, *extra):
    return subprocess.run([orch, "run", case, "--out", os.path.join(out, name), "--force", *extra],
                          capture_output=True, text=True, timeout=300)


first = run("first")
if first.returncode != 0:
    print(first.stdout[-2000:], first.stderr[-2000:])
    sys.exit(1)
src = os.path.join(out, "first")
cases = [
    ("a material changed", ["--set", "bodies.upper.material.E=2e6"], 2, "bodies.upper.material.E: 1000.0 -> 2000000.0"),
    ("another case", ["--set", "name=another_case"], 2, 'case: "tied_blocks" -> "another_case"'),
    ("a longer run (compatible)", ["--set", "time.end=1.5"], 0, ""),
    ("other coupling settings (compatible)", ["--set", "coupling.max_iterations=80", "--set", "time.end=1.5"], 0, ""),
]
for k, (what, sets, code, expect) in enumerate(cases):
    p = run(f"restart{k}", "--restart-from", src, *sets)
    ok = p.returncode == code and expect in p.stderr
    print(("ok      " if ok else "FAILED  ") + f"{what}: exit {p.returncode}" + (f"\n{p.stderr[-1500:]}" if not ok else
          (f"; {p.stderr.strip().splitlines()[1] if code else ''}")))
    if not ok:
        failures.append(what)
sys.exit(1 if failures else 0)
