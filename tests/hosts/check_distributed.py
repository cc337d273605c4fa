"""A coupled case with its participants on other hosts gives the numbers of the one-host run.

Builds a lab of three hosts (tests/hosts/hosts_lab.py): the orchestrator on h0, participants on
h1 (sharing the file system) and h2 (its own work directory; the orchestrator gathers its results),
launched by ssh or mpirun. Then checks: every metric and every monitored value equal to the last
bit, the same residuals and iterations in every window, the results gathered, the keys gone,
ZeroMQ off loopback secured with CURVE on the hosts' own addresses.

  check_distributed.py ORCHESTRATOR CASE OUT --place fluid=h1,solid=h2 [--launcher ssh] [--set k=v]...
Exit 77 (skipped) where the lab cannot be built (not root).
"""
import argparse
import csv
import glob
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hosts_lab import Lab, begin  # noqa: E402


def csv_rows(path, drop=lambda c: False):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if not drop(c)]
    return [[r[i] for i in keep] for r in rows]


def timing(column):  # wall-clock columns differ from run to run by nature
    return column.endswith("_s") or column.startswith("solve_s")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--place", required=True)
    ap.add_argument("--launcher", default="ssh")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    sets = begin(a.out, a.set)
    one = os.path.join(a.out, "one_host")
    t0 = time.time()
    r = subprocess.run([a.orchestrator, "run", a.case, "--out", one] + sets, capture_output=True, text=True)
    t_one = time.time() - t0
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
        return 1
    place = dict(p.split("=") for p in a.place.split(","))
    failures = []
    with Lab(3) as lab:
        work2 = os.path.join(lab.dir, "h2-work")
        os.makedirs(work2)
        hosts = lab.hosts_yaml(os.path.join(a.out, "hosts.yaml"), a.launcher,
                               [lab.host_entry(0), lab.host_entry(1),
                                lab.host_entry(2, shared_fs=False, workdir=work2)])
        spread = os.path.join(a.out, "spread")
        placement = sum((["--set", f"participants.{p}.host={h}"] for p, h in place.items()), [])
        t0 = time.time()
        r = lab.run(0, [a.orchestrator, "run", a.case, "--hosts", hosts, "--out", spread] + sets + placement)
        t_spread = time.time() - t0
        if r.returncode != 0:
            print(r.stdout[-3000:], r.stderr[-3000:])
            for log in glob.glob(spread + "/logs/*.log"):
                print("==", log, open(log).read()[-1500:])
            return 1
        left = lab.ssh(2, f"find {work2} -path '*/.keys*'").stdout.split()
        if left:
            failures.append(f"keys left on h2: {left}")
    if os.path.exists(os.path.join(spread, ".keys")):
        failures.append("keys left in the run directory")
    s1 = json.load(open(os.path.join(one, "summary.json")))
    s2 = json.load(open(os.path.join(spread, "summary.json")))
    print(f"one host: {t_one:.1f} s; spread over {sorted(set(place.values()))} ({a.launcher}): {t_spread:.1f} s")
    for p, h in place.items():
        got = s2["participants"].get(p, {}).get("host")
        if got != h:
            failures.append(f"participant {p} ran on {got}, not {h}")
        if not os.path.exists(os.path.join(spread, "reports", p + ".json")):
            failures.append(f"the report of {p} (host {h}) is not in the run directory")
        log = open(os.path.join(spread, "logs", p + ".log")).read()
        address = lab.addresses[int(h[1:])]
        if not re.search(r"listening on tcp://%s:\d+ \(CURVE\)" % re.escape(address), log):
            failures.append(f"{p}'s log does not show its CURVE socket on {address}")
    m1, m2 = s1["metrics"], s2["metrics"]
    if set(m1) != set(m2):
        failures.append(f"metrics differ in names: {sorted(set(m1) ^ set(m2))}")
    for k in sorted(set(m1) & set(m2)):
        if m1[k] != m2[k]:
            failures.append(f"metric {k}: {m1[k]!r} on one host, {m2[k]!r} spread")
    for k in ("converged_windows", "iterations_total", "iterations_max"):
        if s1["coupling"][k] != s2["coupling"][k]:
            failures.append(f"coupling {k}: {s1['coupling'][k]} vs {s2['coupling'][k]}")
    compared = 0
    for f1 in sorted(glob.glob(os.path.join(one, "*.csv"))):
        name = os.path.basename(f1)
        f2 = os.path.join(spread, name)
        if not os.path.exists(f2):
            failures.append(f"{name} is missing from the spread run")
            continue
        if csv_rows(f1, timing) != csv_rows(f2, timing):
            failures.append(f"{name} differs (beyond its timing columns)")
        compared += 1
    print(f"{len(m1)} metrics and {compared} tables compared; {s1['coupling']['converged_windows']} windows, "
          f"{s1['coupling']['iterations_total']} iterations")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
