"""A host that vanishes mid-run stops the whole run quickly, and the run continues elsewhere.

In a lab of three hosts (the orchestrator on h0, the substrate on h1, the layer on h2), h2's link
is cut once a few windows are done. Every participant must stop within 10 s of the cut (the
orchestrator ended, and no process of the run left on any host), the summary must name h2 and
its participant, and `--restart-from` that run with a two-host placement (the substrate on h0,
the layer on h1) must reproduce the uninterrupted one-host run after the restart time.

  check_host_loss.py ORCHESTRATOR CASE OUT --cut-after-windows N --monitor P:NAME... [--rtol R] [--set k=v]...
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from check_restart import monitor as series  # noqa: E402
from hosts_lab import Lab, begin  # noqa: E402


def windows_done(progress):
    if not os.path.exists(progress):
        return 0
    n = 0
    for line in open(progress):
        try:
            n += json.loads(line).get("kind") == "window"
        except ValueError:
            pass
    return n


def processes_of(run_dir):
    r = subprocess.run(["pgrep", "-f", run_dir], capture_output=True, text=True)
    return [int(p) for p in r.stdout.split()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--cut-after-windows", type=int, default=10)
    ap.add_argument("--monitor", action="append", required=True)
    ap.add_argument("--rtol", type=float, default=1e-7)
    ap.add_argument("--launcher", default="ssh")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    sets = begin(a.out, a.set + ["output.checkpoint_every=1"])
    d = lambda n: os.path.join(a.out, n)  # noqa: E731
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    straight = subprocess.run([a.orchestrator, "run", a.case, "--out", d("straight")] + sets,
                              capture_output=True, text=True)
    expect(straight.returncode == 0, "the uninterrupted one-host run")
    with Lab(3) as lab:
        three = lab.hosts_yaml(d("hosts3.yaml"), a.launcher)
        placed = ["--set", "participants.substrate.host=h1", "--set", "participants.layer.host=h2"]
        # Ctrl-C reaches the participants on the other hosts: their sessions close, they get TERM.
        stop = d("interrupted")
        run = lab.popen(0, [a.orchestrator, "run", a.case, "--hosts", three, "--out", stop] + placed + sets,
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while windows_done(os.path.join(stop, "progress.jsonl")) < 3 and run.poll() is None:
            time.sleep(0.05)
        run.send_signal(signal.SIGINT)
        t_int = time.time()
        run.wait(30)
        while processes_of(stop) and time.time() - t_int < 10:
            time.sleep(0.1)
        s = json.load(open(os.path.join(stop, "summary.json")))
        t_stop = time.time() - t_int
        expect(run.returncode == 130 and s.get("status") == "interrupted" and not processes_of(stop) and t_stop < 6,
               f"Ctrl-C stops the participants on every host in {t_stop:.1f} s: exit {run.returncode}, "
               f"status {s.get('status')}")
        cut = d("cut")
        run = lab.popen(0, [a.orchestrator, "run", a.case, "--hosts", three, "--out", cut] + placed + sets,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        deadline = time.time() + 300
        while windows_done(os.path.join(cut, "progress.jsonl")) < a.cut_after_windows and time.time() < deadline:
            if run.poll() is not None:
                break
            time.sleep(0.05)
        expect(run.poll() is None, f"the run is going after {a.cut_after_windows} windows")
        lab.cut(2)
        t_cut = time.time()
        try:
            out, _ = run.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            run.kill()
            out, _ = run.communicate()
        t_orchestrator = time.time() - t_cut
        while processes_of(cut) and time.time() - t_cut < 10:
            time.sleep(0.1)
        left = processes_of(cut)
        t_all = time.time() - t_cut
        expect(t_orchestrator <= 10 and not left,
               f"every participant stopped {t_all:.1f} s after the cut (orchestrator {t_orchestrator:.1f} s; "
               f"limit 10 s; left: {left})")
        s = json.load(open(os.path.join(cut, "summary.json")))
        expect(s.get("status") == "failed" and s.get("failed_host") == "h2" and s.get("failed_participant") == "layer",
               f"the summary names host h2 and participant layer: status {s.get('status')}, host "
               f"{s.get('failed_host')}, participant {s.get('failed_participant')}: {s.get('reason', '')[:160]}")
        two = lab.hosts_yaml(d("hosts2.yaml"), a.launcher, entries=[lab.host_entry(0), lab.host_entry(1)])
        again = lab.run(0, [a.orchestrator, "run", a.case, "--hosts", two, "--out", d("again"), "--restart-from", cut,
                            "--set", "participants.layer.host=h1"] + sets)
        line = next((x for x in again.stdout.splitlines() if "restarting at t" in x), "")
        expect(again.returncode == 0 and line, f"the restart on two hosts runs: {line.strip()}")
        if again.returncode != 0:
            print(again.stdout[-2000:], again.stderr[-2000:])
    if fails:
        return 1
    t1 = float(line.split("t = ")[1].split()[0])
    for m in a.monitor:
        participant, name = m.split(":")
        ref, got = series(d("straight"), name, participant), series(d("again"), name, participant)
        common = sorted(t for t in got if t in ref and t > t1)
        scale = max(abs(v) for v in ref.values()) or 1.0
        worst = max(abs(got[t] - ref[t]) for t in common) / scale if common else float("inf")
        expect(len(common) > 0 and worst <= a.rtol,
               f"{participant}.{name} at {len(common)} times after t = {t1:g}: largest difference {worst:.2e} "
               f"of its range (limit {a.rtol:g})")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
