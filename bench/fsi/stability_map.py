#!/usr/bin/python3
"""Stability map of the partitioned scheme: an FSI3-like start-up (half grid, dt = 0.01, five
windows, tolerance 1e-6, at most 40 iterations per window) for density ratios rho_s / rho_f =
100, 10, 1, 0.1 with IQN-ILS, Aitken and constant relaxation. Prints the table and writes
stability_map.png and stability_map.csv.

  bench/fsi/stability_map.py [--out DIR] [--omega W] [--windows N]
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
ORCH = os.path.join(ROOT, "build", "bin", "orchestrator")
CASE = os.path.join(ROOT, "cases", "verify", "turek_hron_fsi3.yaml")
RATIOS = [100, 10, 1, 0.1]
METHODS = ["iqn-ils", "aitken", "constant"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "bench_fsi_stability"))
    ap.add_argument("--omega", type=float, default=0.5, help="constant relaxation factor (and first step)")
    ap.add_argument("--windows", type=int, default=5)
    ap.add_argument("--replot", action="store_true", help="only redraw from DIR/stability_map.csv")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.replot:
        rows = list(csv.DictReader(open(os.path.join(a.out, "stability_map.csv"))))
        for r in rows:
            r["ratio"], r["iterations_mean"] = float(r["ratio"]), float(r["iterations_mean"])
        return plot(rows, a)
    rows = []
    print("| rho_s / rho_f | acceleration | status | windows | iterations mean | max | wall [s] | failure |")
    print("|---|---|---|---|---|---|---|---|")
    for ratio in RATIOS:
        for method in METHODS:
            out = os.path.join(a.out, f"ratio{ratio}_{method}")
            cmd = [ORCH, "run", CASE, "--out", out, "--force", "--set", "parameters.r=0.5", "--set", "parameters.dt=0.01",
                   "--set", f"time.end={0.01 * a.windows}", "--set", f"parameters.rho_s={1000 * ratio}",
                   "--set", f"coupling.acceleration.type={method}",
                   "--set", f"coupling.acceleration.initial_relaxation={a.omega}"]
            subprocess.run(cmd, capture_output=True, text=True)
            s = json.load(open(os.path.join(out, "summary.json")))
            c = s.get("coupling", {})
            ok = s.get("status") == "ok"
            why = ""
            if not ok:  # the participant's own error line says where and how it failed
                lines = [l for l in s.get("last_log_lines", []) if "error:" in l]
                why = (lines[-1].split("error:", 1)[1] if lines else s.get("reason", "")).strip()
                why = why.replace("coupling stopped: ", "").replace("|", "")[:110]
            row = {"ratio": ratio, "method": method, "status": s.get("status"),
                   "windows": c.get("converged_windows", 0), "iterations_mean": c.get("iterations_mean", 0),
                   "iterations_max": c.get("iterations_max", 0), "wall_s": s.get("wall_s", 0), "failure": why}
            rows.append(row)
            print(f"| {ratio} | {method} | {row['status']} | {row['windows']} | {row['iterations_mean']:.2f} "
                  f"| {row['iterations_max']} | {row['wall_s']:.1f} | {why} |")
            sys.stdout.flush()
    with open(os.path.join(a.out, "stability_map.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return plot(rows, a)


def plot(rows, a):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, (method, marker) in enumerate(zip(METHODS, "osd")):
        pts = [r for r in rows if r["method"] == method]
        ok = [r for r in pts if r["status"] == "ok"]
        bad = [r for r in pts if r["status"] != "ok"]
        line, = ax.semilogx([r["ratio"] for r in ok], [r["iterations_mean"] for r in ok], marker + "-",
                            label=method if method != "constant" else f"constant {a.omega}")
        if bad:
            ax.semilogx([r["ratio"] for r in bad], [41.5 + 1.5 * k] * len(bad), "x", ms=10, mew=2,
                        color=line.get_color())
    ax.axhline(40, color="grey", lw=0.8, ls="--")
    ax.text(0.3, 38, "x (above the line): failed, see the table", fontsize=8)
    ax.set_xlabel("density ratio rho_s / rho_f")
    ax.set_ylabel("coupling iterations per window (mean)")
    ax.set_ylim(0, 47)
    ax.set_title(f"stability map: FSI3 start-up, {a.windows} windows, tolerance 1e-6")
    ax.legend()
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "stability_map.png"), dpi=110)
    print("plot:", os.path.join(a.out, "stability_map.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
