"""A stranger on the run's network cannot take part: a rogue client in a fourth host connects to
a participant's CURVE port while the run is going and sends well-formed coupling messages that
claim to come from a real participant, without CURVE and with a key pair of its own. The
participant refuses both and logs it; the run's numbers are those of the undisturbed one-host run
to the last bit.

  check_rogue.py ORCHESTRATOR ROGUE_PEER CASE OUT [--set k=v]...
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hosts_lab import Lab, begin  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("rogue")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    sets = begin(a.out, a.set)
    one = os.path.join(a.out, "one_host")
    r = subprocess.run([a.orchestrator, "run", a.case, "--out", one] + sets, capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout[-2000:], r.stderr[-2000:])
        return 1
    failures = []
    with Lab(4) as lab:
        hosts = lab.hosts_yaml(os.path.join(a.out, "hosts.yaml"), "ssh", [lab.host_entry(i) for i in range(3)])
        spread = os.path.join(a.out, "spread")
        run = lab.popen(0, [a.orchestrator, "run", a.case, "--hosts", hosts, "--out", spread,
                            "--set", "participants.fluid.host=h1", "--set", "participants.solid.host=h2"] + sets,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        log = os.path.join(spread, "logs", "solid.log")
        endpoint = None
        for _ in range(400):
            if os.path.exists(log):
                m = re.search(r"listening on (tcp://198\.51\.100\.3:\d+) \(CURVE\)", open(log).read())
                if m:
                    endpoint = m.group(1)
                    break
            time.sleep(0.025)
        if not endpoint:
            run.kill()
            print("the solid never listened on h2:", run.communicate()[0][-2000:])
            return 1
        # The participant's public key is public; a stranger may know it. Its secret is not.
        with open(os.path.join(spread, ".keys", "solid")) as f:
            public = next(line.split()[2] for line in f if line.startswith("self "))

        rogue = lab.run(3, [a.rogue, endpoint, public, "any-run", "fluid", "1.5"])
        print(rogue.stdout.strip(), rogue.stderr.strip())
        out, _ = run.communicate(timeout=600)
        if run.returncode != 0:
            print(out[-3000:])
            return 1
    solid_log = open(log).read()
    refusals = [line for line in solid_log.splitlines() if "refused a connection" in line]
    print(f"{len(refusals)} refusals logged by the solid, e.g.:")
    for line in refusals[:2] + [line for line in refusals if "key" in line][:1]:
        print("   ", line)
    if not any("refused a connection on tcp://198.51.100.3" in line for line in refusals):
        failures.append("the connection without CURVE was not logged as refused (a failed handshake)")
    if not any("198.51.100.4" in line and "belongs to no participant" in line for line in refusals):
        failures.append("the connection with a stranger's key was not logged as refused (from 198.51.100.4)")
    if "rogue" in solid_log or "ignored a message" in solid_log:
        failures.append("a rogue message reached the coupling")
    if not rogue.stdout.strip().endswith("got 0 answers"):
        failures.append(f"the rogue got an answer, or did not run: {rogue.stdout.strip()} {rogue.stderr.strip()}")
    m1 = json.load(open(os.path.join(one, "summary.json")))["metrics"]
    m2 = json.load(open(os.path.join(spread, "summary.json")))["metrics"]
    for k in sorted(m1):
        if m1[k] != m2.get(k):
            failures.append(f"metric {k}: {m1[k]!r} undisturbed, {m2.get(k)!r} with the rogue")
    print(f"{len(m1)} metrics compared with the undisturbed one-host run")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
