"""`validate` and `plan` with hosts: the placement shown, each host reached and its address
checked against the host's own, an unreachable host named with the reason.

  check_hosts_validate.py ORCHESTRATOR CASE OUT
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hosts_lab import Lab, begin  # noqa: E402


def main():
    orch, case, out = sys.argv[1:4]
    begin(out)
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    place = ["--set", "participants.solid.host=h1"]
    with Lab(2) as lab:
        good = lab.hosts_yaml(os.path.join(out, "good.yaml"))
        r = lab.run(0, [orch, "validate", case, "--hosts", good] + place)
        expect(r.returncode == 0, f"validate with reachable hosts: exit {r.returncode} {r.stderr.strip()[:200]}")
        r = lab.run(0, [orch, "plan", case, "--hosts", good] + place)
        plan = json.loads(r.stdout) if r.returncode == 0 else {}
        hosts = {p["name"]: p.get("host") for p in plan.get("participants", [])}
        expect(hosts == {"fluid": "h0", "solid": "h1"} and plan.get("orchestrator_host") == "h0"
               and plan.get("launcher") == "ssh" and plan.get("hosts", {}).get("h1", {}).get("address") == lab.addresses[1],
               f"plan shows the placement: {hosts}, orchestrator on {plan.get('orchestrator_host')}, "
               f"launcher {plan.get('launcher')}")
        # Logged in at h1's address, but the run's address for it is one it does not have.
        wrong = lab.host_entry(1)
        wrong["ssh"]["host"] = lab.addresses[1]
        wrong["address"] = "198.51.100.99"
        bad = lab.hosts_yaml(os.path.join(out, "foreign_address.yaml"), entries=[lab.host_entry(0), wrong])
        r = lab.run(0, [orch, "validate", case, "--hosts", bad] + place)
        msg = r.stderr.strip()
        expect(r.returncode == 2 and re.search(r"foreign_address\.yaml:\d+: error: 198\.51\.100\.99 is not an address of "
                                               r"host 'h1' \(it has [^)]*198\.51\.100\.2", msg),
               f"an address that is not the host's is refused at its line: {msg[:200]}")
        # A login key the host does not accept.
        key = os.path.join(lab.dir, "stranger")
        subprocess.run(["ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", key], check=True)
        locked = lab.host_entry(1)
        locked["ssh"]["key"] = key
        bad = lab.hosts_yaml(os.path.join(out, "refused_key.yaml"), entries=[lab.host_entry(0), locked])
        r = lab.run(0, [orch, "validate", case, "--hosts", bad] + place)
        msg = r.stderr.strip()
        expect(r.returncode == 2 and "cannot reach host 'h1' (198.51.100.2) over ssh" in msg and "Permission denied" in msg,
               f"a host that refuses the login is named with ssh's reason: {msg[:240]}")
        # launcher: local keeps the names but runs everyone here on loopback.
        local = lab.hosts_yaml(os.path.join(out, "local.yaml"), "local")
        r = lab.run(0, [orch, "run", case, "--hosts", local, "--out", os.path.join(out, "local_run"),
                        "--set", "time.end=0.05"] + place)
        launched = json.load(open(os.path.join(out, "local_run", "participants.json"))) if r.returncode == 0 else []
        expect(r.returncode == 0 and launched and all("host" not in p for p in launched),
               f"launcher local runs every participant here: exit {r.returncode}, {len(launched)} launched")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
