#!/usr/bin/env python3
"""Hertz line contact against the computed contact state of a run directory.

  check_hertz.py RUN_DIR E1 NU1 E2 NU2 R [--max-error 0.05]

Reads RUN_DIR/contact_touch.csv (slave nodes: x, y, lambda, active, weight). The force per depth
is P' = sum(weight * lambda). Hertz: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2,
a = sqrt(4 P' R / (pi E*)), p_max = 2 P' / (pi a). The computed half-width and peak come from a
least-squares fit of the exact Hertz profile shape p^2 = p_max^2 (1 - x^2 / a^2) to the active
nodes in the inner 80 % of the contact zone, so that neither is read off a single node.
"""
import csv
import json
import math
import sys


def main():
    run, E1, n1, E2, n2, R = sys.argv[1], *map(float, sys.argv[2:7])
    limit = float(sys.argv[sys.argv.index("--max-error") + 1]) if "--max-error" in sys.argv else 0.05
    rows = [dict((k, float(v)) for k, v in r.items()) for r in csv.DictReader(open(f"{run}/contact_touch.csv"))]
    P = sum(r["weight"] * r["lambda"] for r in rows)
    Estar = 1 / ((1 - n1 ** 2) / E1 + (1 - n2 ** 2) / E2)
    a_h = math.sqrt(4 * P * R / (math.pi * Estar))
    p_h = 2 * P / (math.pi * a_h)
    active = [r for r in rows if r["active"] > 0]
    xc = sum(r["x"] * r["lambda"] for r in active) / sum(r["lambda"] for r in active)
    a0 = max(abs(r["x"] - xc) for r in active)
    fit = [r for r in active if abs(r["x"] - xc) < 0.8 * a0]
    # p^2 = A - B x^2: linear least squares in (1, x^2)
    n = len(fit)
    sx = sum((r["x"] - xc) ** 2 for r in fit)
    sxx = sum((r["x"] - xc) ** 4 for r in fit)
    sy = sum(r["lambda"] ** 2 for r in fit)
    sxy = sum((r["x"] - xc) ** 2 * r["lambda"] ** 2 for r in fit)
    det = n * sxx - sx * sx
    A = (sy * sxx - sx * sxy) / det
    B = (sy * sx - n * sxy) / det
    p_fit, a_fit = math.sqrt(A), math.sqrt(A / B)
    err_a, err_p = abs(a_fit / a_h - 1), abs(p_fit / p_h - 1)
    out = {"hertz_force": P, "hertz_a_exact": a_h, "hertz_a": a_fit, "hertz_pmax_exact": p_h, "hertz_pmax": p_fit,
           "hertz_a_rel_err": err_a, "hertz_pmax_rel_err": err_p, "active_nodes": len(active), "fit_nodes": n}
    print(json.dumps(out, indent=2))
    json.dump(out, open(f"{run}/hertz_metrics.json", "w"), indent=2)
    ok = err_a <= limit and err_p <= limit
    print(("ok" if ok else "FAIL") + f": hertz_a_rel_err = {err_a:.4f}, hertz_pmax_rel_err = {err_p:.4f} (limit {limit})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
