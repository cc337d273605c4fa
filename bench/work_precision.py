#!/usr/bin/env python3
"""One work-precision table (issue 26, item 4): each verified family at its resolutions, through
`orchestrator run`, with the error against its reference, the wall time, the unknowns and where
the time went per participant (solver, coupling, waiting).

  bench/work_precision.py [--families fluid,fsi1,hertz,terzaghi,layer] [--out DIR] [--csv FILE]
                          [--plot FILE]

Prints the table; --csv writes it, --plot draws error against wall time and against unknowns,
one line per family (log axes). Runs build/bin/orchestrator (./asperity build first). The FSI1
levels take minutes; everything together about a quarter of an hour on 2 cores.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
ORCH = os.path.join(ROOT, "build", "bin", "orchestrator")


def fluid_grid(n):
    """Schaefer-Turek 2D-1 with n cells across [0.1, 0.35] around the cylinder (D/h = n / 5)."""
    return [f"bodies.fluid.grid.x=[{{to: 0.1, cells: {n // 4}, grading: 0.25}}, {{to: 0.35, cells: {n}}}, "
            f"{{to: 2.2, cells: {n * 3 // 2}, grading: 16}}]",
            f"bodies.fluid.grid.y=[{{to: 0.1, cells: {n // 4}, grading: 0.25}}, {{to: 0.3, cells: {n * 4 // 5}}}, "
            f"{{to: 0.41, cells: {n // 4}, grading: 4}}]"]


def hertz_error(run):
    """The Hertz half-width error of a run (tests/tools/check_hertz.py, from the contact state)."""
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "tools", "check_hertz.py"), run, "1000", "0.3",
                        "1000", "0.3", "1", "--max-error", "1"], capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if "hertz_a_rel_err" in line and "=" in line:
            return float(line.split("hertz_a_rel_err = ")[1].split(",")[0])
    return None


FAMILIES = {
    "fluid": {"title": "fluid: Schaefer-Turek 2D-1, drag", "case": "cases/verify/schaefer_turek_2d1.yaml",
              "error": "drag_rel_error",
              "levels": [("D/h 8", fluid_grid(40)), ("D/h 16", fluid_grid(80)), ("D/h 32", fluid_grid(160))]},
    "fsi1": {"title": "FSI: Turek-Hron FSI1, uy_A", "case": "cases/verify/turek_hron_fsi1.yaml",
             "error": "uy_A_rel_error",
             "levels": [("r 0.5", ["parameters.r=0.5"]), ("r 1", ["parameters.r=1"]), ("r 1.5", ["parameters.r=1.5"])]},
    "hertz": {"title": "contact: Hertz, half-width", "case": "cases/verify/hertz.yaml", "error": hertz_error,
              "levels": [("coarse meshes", ["bodies.block.mesh.file=../meshes/hertz_block_coarse.msh",
                                             "bodies.cylinder.mesh.file=../meshes/hertz_cylinder_coarse.msh"]),
                         ("case meshes", [])]},
    "terzaghi": {"title": "poro: Terzaghi, pore pressure", "case": "cases/verify/terzaghi.yaml",
                 "error": "p_rel_err_max",
                 "levels": [(f"{n} cells", [f"bodies.column.mesh.cells=[1, {n}]"]) for n in (10, 20, 40)]},
    "layer": {"title": "layer: squeezed leak vs 1D reduction", "case": "cases/verify/layer_squeeze.yaml",
              "error": "leak_rel_err_max",
              "levels": [(f"{nx} x {ny}", [f"bodies.layer.mesh.cells=[{nx}, {ny}]"])
                         for nx, ny in ((25, 1), (50, 2), (100, 4))]},
}


def run_level(family, spec, label, sets, out_root):
    out = os.path.join(out_root, family + "_" + label.replace(" ", "_").replace("/", ""))
    cmd = [ORCH, "run", os.path.join(ROOT, spec["case"]), "--out", out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    summary = {}
    if os.path.exists(os.path.join(out, "summary.json")):
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
    metrics = summary.get("metrics", {})
    error = spec["error"](out) if callable(spec["error"]) else metrics.get(spec["error"])
    parts = summary.get("participants", {})
    split = ", ".join(f"{n} {p.get('solver_s', p.get('solve_s', 0)) or 0:.2f}/{p.get('coupling_s', 0) or 0:.2f}"
                      for n, p in parts.items() if isinstance(p, dict))
    return {"family": family, "level": label, "status": summary.get("status", f"exit {p.returncode}"),
            "error": error, "wall_s": summary.get("wall_s"), "dofs": summary.get("dofs"),
            "iterations_mean": summary.get("coupling", {}).get("iterations_mean"),
            "split": split}


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    for family in dict.fromkeys(r["family"] for r in rows):
        pts = sorted((r["wall_s"], r["dofs"], r["error"]) for r in rows
                     if r["family"] == family and r["status"] == "ok" and r["error"])
        if not pts:
            continue
        title = FAMILIES[family]["title"]
        axes[0].loglog([p[0] for p in pts], [p[2] for p in pts], "o-", label=title)
        pts_d = sorted(pts, key=lambda p: p[1])
        axes[1].loglog([p[1] for p in pts_d], [p[2] for p in pts_d], "o-", label=title)
    axes[0].set_xlabel("wall time of the run [s]")
    axes[1].set_xlabel("unknowns [-]")
    for ax in axes:
        ax.set_ylabel("relative error against the reference [-]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[0].set_title("work-precision: error against run time")
    axes[1].set_title("error against unknowns")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "work_precision"))
    ap.add_argument("--csv")
    ap.add_argument("--plot")
    a = ap.parse_args()
    rows = []
    print(f"{'family':9} {'level':15} {'status':7} {'error':>9} {'wall [s]':>9} {'unknowns':>9} {'its':>5}  "
          "solver/coupling s per participant")
    for family in a.families.split(","):
        spec = FAMILIES[family]
        for label, sets in spec["levels"]:
            r = run_level(family, spec, label, sets, a.out)
            rows.append(r)
            err = f"{r['error']:.2e}" if isinstance(r["error"], (int, float)) else "-"
            its = f"{r['iterations_mean']:.1f}" if isinstance(r["iterations_mean"], (int, float)) else "-"
            print(f"{family:9} {label:15} {r['status']:7} {err:>9} {r['wall_s'] or 0:9.2f} {r['dofs'] or 0:>9} {its:>5}  "
                  f"{r['split']}", flush=True)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    if a.plot:
        plot(rows, a.plot)
    return 0 if all(r["status"] == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
