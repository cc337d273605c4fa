"""Run directories (issue 25, item 2): two runs of one case started in the same second get two
directories; an existing run directory as --out is refused unless --force; --force deletes only
what looks like a run directory.

  check_run_dirs.py ORCHESTRATOR CASE
"""
import os
import subprocess
import sys
import tempfile

orch, case = sys.argv[1], os.path.abspath(sys.argv[2])
failures = []


def check(what, ok, detail=""):
    print(("ok      " if ok else "FAILED  ") + what + (": " + detail if detail and not ok else ""))
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as tmp:
    # Two runs at once, no --out: runs/NAME-STAMP and runs/NAME-STAMP-2 (or two seconds).
    procs = [subprocess.Popen([orch, "run", case], cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True) for _ in range(2)]
    outs = [p.communicate(timeout=300)[0] for p in procs]
    check("both simultaneous runs succeed", all(p.returncode == 0 for p in procs), "\n".join(outs)[-2000:])
    dirs = sorted(os.listdir(os.path.join(tmp, "runs")))
    check("they wrote two directories", len(dirs) == 2, str(dirs))
    first = os.path.join(tmp, "runs", dirs[0])
    check("each has its summary", all(os.path.exists(os.path.join(tmp, "runs", d, "summary.json")) for d in dirs))

    # An existing run directory as --out: refused, unless --force.
    p = subprocess.run([orch, "run", case, "--out", first], capture_output=True, text=True, timeout=300)
    check("an existing run directory is refused", p.returncode == 2 and "exists and is not empty" in p.stderr
          and "--force" in p.stderr, p.stderr)
    marker = os.path.join(first, "stale.txt")
    open(marker, "w").write("from the old run")
    p = subprocess.run([orch, "run", case, "--out", first, "--force"], capture_output=True, text=True, timeout=300)
    check("--force replaces it", p.returncode == 0 and not os.path.exists(marker)
          and os.path.exists(os.path.join(first, "summary.json")), p.stderr[-2000:])

    # --force does not empty a directory that is not a run's.
    other = os.path.join(tmp, "documents")
    os.makedirs(other)
    open(os.path.join(other, "thesis.tex"), "w").write("precious")
    p = subprocess.run([orch, "run", case, "--out", other, "--force"], capture_output=True, text=True, timeout=300)
    check("--force keeps a directory that is not a run's", p.returncode == 2 and "does not look like a run directory"
          in p.stderr and os.path.exists(os.path.join(other, "thesis.tex")), p.stderr)
    # --out a file.
    p = subprocess.run([orch, "run", case, "--out", os.path.join(other, "thesis.tex")], capture_output=True,
                       text=True, timeout=300)
    check("--out a file is refused", p.returncode == 2 and "is a file" in p.stderr, p.stderr)

sys.exit(1 if failures else 0)
