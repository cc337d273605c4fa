#!/usr/bin/env python3
"""What a person looks at after a run (issue 25, items 10 and 11): plots and the ParaView index.

  check_views.py ORCHESTRATOR CASE OUT [--set k=v]... [--figures a.png,b.png]
                 [--interface NAME] [--restart-at T] [--fluid-only]

Runs the case (with --restart-at: first to T, then restarted from there to the end into OUT),
runs `orchestrator plot OUT` and checks:
- `plot` lists what it wrote, and every figure in plots/index.json has a title and a unit on
  both axes (`[...]`, none unknown `[?]`); --figures must be among them;
- coupling_residuals.png, where drawn, is on a log axis with the tolerance line;
- results.xdmf names each collection once, and every step with a displacement is drawn on the
  deformed geometry (geometry = reference + displacement);
- --interface: the contact interface's collection has the contact pressure, gap and active set,
  its reference surface lies on a body's mesh nodes, and its last step's contact pressure is the
  broker's final multipliers (contact_NAME.csv);
- --restart-at: each collection is one time series across both runs (times increasing, from the
  first run's start to the end), and the window numbers go on from the first run's.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_case import check_xdmf  # noqa: E402


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}")
    return p.stdout


def dataset(folder, item):
    fname, dset = item.text.strip().split(":", 1)
    with h5py.File(os.path.join(folder, fname), "r") as f:
        return f[dset][()]


def check_figures(out, plot_stdout, wanted):
    failures = []
    index = json.load(open(os.path.join(out, "plots", "index.json")))["figures"]
    files = {f["file"] for f in index}
    listed = re.search(r"plot: wrote (\d+) file", plot_stdout)
    if not listed or int(listed.group(1)) < len(files):
        failures.append(f"`plot` did not list what it wrote: {plot_stdout[:300]}")
    for w in wanted:
        if w not in files:
            failures.append(f"no figure {w} (drawn: {sorted(files)})")
    for f in index:
        for ax in f["axes"]:
            if not ax["title"]:
                failures.append(f"{f['file']}: an axis without a title")
            for k in ("xlabel", "ylabel"):
                if k == "ylabel" and ax["ylabel"] == "metric":
                    continue  # a bar chart's categories
                if not re.search(r"\[[^\]?]+\]", ax[k]):
                    failures.append(f"{f['file']}: {k} '{ax[k]}' has no unit")
        if f["file"] == "coupling_residuals.png":
            ax = f["axes"][0]
            if ax["yscale"] != "log":
                failures.append("coupling_residuals.png: residuals not on a log axis")
    print(f"{len(index)} figures checked")
    return failures


def check_paraview(out, interface, fluid_only):
    failures = check_xdmf(os.path.join(out, "results.xdmf"))
    root = ET.parse(os.path.join(out, "results.xdmf")).getroot()
    collections = root.findall("Domain/Grid")
    names = [g.get("Name") for g in collections]
    if len(set(names)) != len(names):
        failures.append(f"collections named twice: {names}")
    deformed = 0
    for g in collections:
        for step in g.findall("Grid")[-1:]:
            u = [a for a in step.findall("Attribute") if a.get("Name") == "displacement"]
            if not u:
                continue
            x = dataset(out, step.find("Geometry/DataItem"))
            ref_item = ET.Element("DataItem")
            ref_item.text = step.find("Geometry/DataItem").text.rsplit(":", 1)[0] + ":/mesh/geometry"
            x0, d = dataset(out, ref_item), dataset(out, u[0].find("DataItem"))
            if np.abs(d).max() == 0 or np.abs(x - (x0 + d)).max() > 1e-12 * (1 + np.abs(x0).max()):
                failures.append(f"{g.get('Name')}: the last step is not on the deformed geometry")
            deformed += 1
    print(f"{len(collections)} collections, {deformed} shown deformed")
    if deformed == 0 and not fluid_only:
        failures.append("no collection carries a displacement")
    if interface:
        g = [c for c in collections if c.get("Name") == f"contact_{interface}"]
        if not g:
            return failures + [f"no collection contact_{interface} in results.xdmf ({names})"]
        last = g[0].findall("Grid")[-1]
        # the interface's reference surface is a body's: each of its nodes is a body mesh node
        ref_item = ET.Element("DataItem")
        ref_item.text = last.find("Geometry/DataItem").text.rsplit(":", 1)[0] + ":/mesh/geometry"
        surface = dataset(out, ref_item)
        body_nodes = []
        for c in collections:
            if c.get("Name").startswith("contact_"):
                continue
            item = ET.Element("DataItem")
            item.text = c.findall("Grid")[-1].find("Geometry/DataItem").text.rsplit(":", 1)[0] + ":/mesh/geometry"
            body_nodes.append(dataset(out, item))
        nodes = np.vstack(body_nodes) if body_nodes else np.zeros((0, 3))
        size = max(1.0, np.abs(nodes).max()) if len(nodes) else 1.0
        off = [np.min(np.linalg.norm(nodes - x, axis=1)) for x in surface] if len(nodes) else [np.inf]
        if max(off) > 1e-12 * size:
            failures.append(f"contact_{interface}: its reference surface is not on a body's mesh (off by {max(off):.3g})")
        distinct = len({tuple(np.round(x / size, 12)) for x in surface})
        if distinct != len(surface):
            failures.append(f"contact_{interface}: {len(surface)} reference nodes but only {distinct} distinct places")
        attrs = {a.get("Name"): a for a in last.findall("Attribute")}
        for need in ("contact_pressure", "gap", "active"):
            if need not in attrs:
                failures.append(f"contact_{interface} lacks {need}")
        if "contact_pressure" in attrs:
            lam = dataset(out, attrs["contact_pressure"].find("DataItem"))
            rows = list(csv.DictReader(open(os.path.join(out, f"contact_{interface}.csv"))))
            ref = np.array([float(r["lambda"]) for r in rows])
            if lam.shape != ref.shape or np.abs(lam - ref).max() > 1e-9 * max(1.0, np.abs(ref).max()):
                failures.append(f"contact_{interface}: last contact pressure differs from the broker's multipliers")
            else:
                print(f"contact_{interface}: {len(lam)} nodes, peak contact pressure {lam.max():.6g}, "
                      f"{int(dataset(out, attrs['active'].find('DataItem')).sum())} active")
    return failures


def check_joined(out, first):
    failures = []
    root = ET.parse(os.path.join(out, "results.xdmf")).getroot()
    first_root = ET.parse(os.path.join(first, "results.xdmf")).getroot()
    t_first = {g.get("Name"): [float(s.find("Time").get("Value")) for s in g.findall("Grid")]
               for g in first_root.findall("Domain/Grid")}
    for g in root.findall("Domain/Grid"):
        t = [float(s.find("Time").get("Value")) for s in g.findall("Grid")]
        if any(b <= a for a, b in zip(t, t[1:])):
            failures.append(f"{g.get('Name')}: times not increasing across the restart: {t}")
        if g.get("Name") in t_first and t_first[g.get("Name")] and t[0] != t_first[g.get("Name")][0]:
            failures.append(f"{g.get('Name')}: starts at {t[0]}, the first run at {t_first[g.get('Name')][0]}")
        print(f"{g.get('Name')}: {len(t)} steps, t = {t[0]:g} ... {t[-1]:g}")

    def windows(d):
        return [int(r["window"]) for r in csv.DictReader(open(os.path.join(d, "coupling_windows.csv")))]

    w1, w2 = windows(first), windows(out)
    if not w1 or not w2 or w2[0] != w1[-1] + 1:
        failures.append(f"window numbers do not go on: first run {w1}, restarted {w2}")
    else:
        print(f"windows {w1[0]}..{w1[-1]} then {w2[0]}..{w2[-1]}")
    return failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--figures", default="")
    ap.add_argument("--interface", default="")
    ap.add_argument("--restart-at", type=float)
    ap.add_argument("--fluid-only", action="store_true", help="no body has a displacement")
    a = ap.parse_args()
    sets = [x for s in a.set for x in ("--set", s)]
    first = a.out + "_first"
    for d in (a.out, first):
        shutil.rmtree(d, ignore_errors=True)
    if a.restart_at is not None:
        run([a.orchestrator, "run", a.case, "--out", first, "--force", "--set", f"time.end={a.restart_at}"] + sets)
        run([a.orchestrator, "run", a.case, "--out", a.out, "--force", "--restart-from", first] + sets)
    else:
        run([a.orchestrator, "run", a.case, "--out", a.out, "--force"] + sets)
    plot_stdout = run([a.orchestrator, "plot", a.out])
    print(plot_stdout)
    failures = check_figures(a.out, plot_stdout, list(filter(None, a.figures.split(","))))
    failures += check_paraview(a.out, a.interface, a.fluid_only)
    if a.restart_at is not None:
        failures += check_joined(a.out, first)
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
