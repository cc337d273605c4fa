"""results.xdmf: every participant's temporal collection in one domain, each named after its
file (study variants and contact interfaces stay apart in ParaView's pipeline browser). A run
restarted from another (restart.json) is joined to it: each collection starts with the steps
the earlier runs wrote before the restart time, so one time series covers the whole history."""
import json
import os
import xml.etree.ElementTree as ET


def history(run):
    """[(run directory, restart time of the run after it)] of the runs this one continues,
    earliest first."""
    out, seen = [], {os.path.abspath(run)}
    here = run
    while True:
        path = os.path.join(here, "restart.json")
        if not os.path.exists(path):
            return list(reversed(out))
        with open(path) as f:
            r = json.load(f)
        src = os.path.abspath(r["from"])
        if src in seen or not os.path.isdir(src):
            return list(reversed(out))
        seen.add(src)
        out.append((src, float(r["t"])))
        here = src


def time_of(step):
    return float(step.find("Time").get("Value"))


def steps_of(path, folder_from, run):
    """The step grids of one participant XDMF with their HDF5 paths made relative to `run`."""
    grid = ET.parse(path).getroot().find("Domain/Grid")
    if grid is None:
        return None, []
    prefix = os.path.relpath(folder_from, run)
    for item in grid.iter("DataItem"):
        if item.get("Format") == "HDF" and item.text:
            item.text = os.path.join(prefix, item.text.strip())
    return grid, [g for g in grid.findall("Grid") if g.find("Time") is not None]


def combine_xdmf(run, written):
    parts = sorted(p for p in os.listdir(os.path.join(run, "results")) if p.endswith(".xdmf")) \
        if os.path.isdir(os.path.join(run, "results")) else []
    if not parts:
        return
    earlier = history(run)
    root = ET.Element("Xdmf", Version="3.0")
    domain = ET.SubElement(root, "Domain")
    for name in parts:
        grid, steps = steps_of(os.path.join(run, "results", name), os.path.join(run, "results"), run)
        if grid is None:
            continue
        grid.set("Name", name[: -len(".xdmf")])
        joined = list(steps)
        for src, t_next in reversed(earlier):  # each earlier run up to where the next one took over
            path = os.path.join(src, "results", name)
            if not os.path.exists(path):
                continue
            _, old = steps_of(path, os.path.join(src, "results"), run)
            eps = 1e-12 * max(1.0, abs(t_next))
            first = time_of(joined[0]) if joined else float("inf")
            joined = [g for g in old if time_of(g) <= t_next + eps and time_of(g) < first - eps] + joined
        for g in steps:
            grid.remove(g)
        for g in joined:
            grid.append(g)
        domain.append(grid)
    out = os.path.join(run, "results.xdmf")
    ET.ElementTree(root).write(out, xml_declaration=True, encoding="utf-8")
    written.add(out)
