"""Every executable answers --help (usage on stdout, exit 0) and --version (exit 0, "asperity X.Y.Z").

  check_help_version.py EXECUTABLE...
"""
import re
import subprocess
import sys

failed = []
for exe in sys.argv[1:]:
    for flag in ("--help", "--version"):
        r = subprocess.run([exe, flag], capture_output=True, text=True, timeout=60)
        ok = r.returncode == 0 and r.stdout.strip() != ""
        if flag == "--version":
            ok = ok and re.search(r"asperity \d+\.\d+\.\d+ \(git [0-9a-z]+\)", r.stdout) is not None
        else:
            ok = ok and "usage" in r.stdout.lower()
        print(f"{exe} {flag}: exit {r.returncode}, {'ok' if ok else 'FAILED'}: {r.stdout.strip().splitlines()[:1]}")
        if not ok:
            failed.append(f"{exe} {flag}")
sys.exit(1 if failed else 0)
