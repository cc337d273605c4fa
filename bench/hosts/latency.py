#!/usr/bin/env python3
"""What a cross-site run costs: coupling time per iteration against the latency between hosts.

Runs the elastic tube (serial-implicit, IQN-ILS) on one host (loopback), then with the fluid and
the solid on two hosts of a namespace lab (tests/hosts/hosts_lab.py) joined by veth links, with
an added one-way delay of 0, 1, 3 and 10 ms per message (the coupling transport's test delay,
ASPERITY_TEST_NETWORK_DELAY_MS: this kernel has no netem). Prints a table, writes
bench/hosts/latency.csv and docs/images/latency.png (unless --quick), and asserts that each ms of
the largest one-way delay adds 1.9 to 2.5 ms per iteration: a serial-implicit iteration waits
for two messages in turn (data there, data back).

  latency.py ORCHESTRATOR [--end T] [--delays 0,1,10] [--quick] [--out DIR]
Needs root (exit 77 otherwise).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "tests", "hosts"))
from hosts_lab import Lab, begin  # noqa: E402

CASE = os.path.join(ROOT, "cases", "coupling", "elastic_tube.yaml")


def per_iteration(run_dir):
    s = json.load(open(os.path.join(run_dir, "summary.json")))
    c = s["coupling"]
    n = c["iterations_total"]
    return {"iterations": n, "wall_ms": 1e3 * c["wall_s"] / n, "overhead_ms": 1e3 * c["overhead_s"] / n,
            "solve_ms": 1e3 * sum(c["solve_s"].values()) / n}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("--end", type=float, default=1.0)
    ap.add_argument("--delays", default="0,1,3,10")
    ap.add_argument("--quick", action="store_true", help="no CSV or plot (the ctest)")
    ap.add_argument("--out", default="/tmp/asperity-latency")
    ap.add_argument("--set", action="append", default=[], help="more case overrides (e.g. coupling.scheme=...)")
    ap.add_argument("--messages", type=float, default=2,
                    help="one-way messages an iteration waits for in turn (2 for serial-implicit)")
    a = ap.parse_args()
    begin(a.out)
    sets = ["--set", f"time.end={a.end}"] + sum((["--set", s] for s in a.set), [])
    rows = []
    one = os.path.join(a.out, "loopback")
    subprocess.run([a.orchestrator, "run", CASE, "--out", one] + sets, check=True, capture_output=True)
    rows.append({"link": "loopback (one host)", "delay_ms": 0.0, **per_iteration(one)})
    with Lab(3) as lab:
        hosts = lab.hosts_yaml(os.path.join(a.out, "hosts.yaml"))
        for d in [float(x) for x in a.delays.split(",")]:
            out = os.path.join(a.out, f"veth_{d:g}ms")
            env = dict(os.environ, ASPERITY_TEST_NETWORK_DELAY_MS=str(d))
            r = lab.run(0, [a.orchestrator, "run", CASE, "--hosts", hosts, "--out", out, "--set",
                            "participants.fluid.host=h1", "--set", "participants.solid.host=h2"] + sets, env=env)
            if r.returncode != 0:
                print(r.stdout[-2000:], r.stderr[-2000:])
                return 1
            rows.append({"link": "veth, two hosts", "delay_ms": d, **per_iteration(out)})
    print(f"{'link':22s} {'delay/ms':>8s} {'its':>5s} {'wall/it ms':>10s} {'overhead/it ms':>14s} {'solve/it ms':>11s}")
    for r in rows:
        print(f"{r['link']:22s} {r['delay_ms']:8g} {r['iterations']:5d} {r['wall_ms']:10.3f} {r['overhead_ms']:14.3f} "
              f"{r['solve_ms']:11.3f}")
    veth = [r for r in rows if r["link"].startswith("veth")]
    base = veth[0]
    fails = []
    # Asserted at the largest delay, where a noisy no-delay time (the machine is shared with other
    # tests) moves the slope least: 0.3 ms of noise is 0.03 there, 0.3 at 1 ms.
    for r in veth[1:]:
        slope = (r["wall_ms"] - base["wall_ms"]) / (r["delay_ms"] - base["delay_ms"])
        asserted = r is veth[-1]
        ok = not asserted or 0.95 * a.messages <= slope <= 1.25 * a.messages
        print(f"{'ok:  ' if ok else 'FAIL:'} {r['delay_ms']:g} ms one way adds {slope:.2f} ms per iteration per ms "
              f"(messages in turn per iteration: {a.messages:g}{'' if asserted else '; not asserted'})")
        if not ok:
            fails.append(r)
        if r["iterations"] != base["iterations"]:
            print(f"FAIL: {r['iterations']} iterations with {r['delay_ms']:g} ms, {base['iterations']} without")
            fails.append(r)
    if not a.quick and not a.set:
        with open(os.path.join(HERE, "latency.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        x = [r["delay_ms"] for r in veth]
        ax.plot(x, [r["wall_ms"] for r in veth], "o-", label="wall time per iteration (two hosts)")
        ax.plot(x, [r["overhead_ms"] for r in veth], "s--", label="of which coupling overhead")
        ax.plot(x, [base["wall_ms"] + 2 * d for d in x], ":", color="gray", label="no-delay time + 2 x delay")
        ax.axhline(rows[0]["wall_ms"], color="k", lw=0.8, label="one host, loopback")
        ax.set_xlabel("added one-way latency between the hosts [ms]")
        ax.set_ylabel("time per coupling iteration [ms]")
        ax.set_title("Elastic tube, serial-implicit IQN-ILS, fluid and solid on two hosts")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "docs", "images", "latency.png"), dpi=120)
        print("wrote bench/hosts/latency.csv and docs/images/latency.png")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
