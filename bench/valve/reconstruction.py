#!/usr/bin/python3
"""The non-return valve's reconstructed geometry and loads (issue 24; docs/paper-scenes.md).

  /usr/bin/python3 bench/valve/reconstruction.py [OUT_PNG]

The seed lacks the paper's figures fig:ex3 and fig:ex3_discret_loads. This script holds the
reconstruction's numbers in one place, prints the estimates that fix them (the paper's open flow,
stationary leak and load peaks against closed-form models) and draws the half model and the two
load cases (default docs/images/valve_reconstruction.png). Units: mm, kPa, ms; the paper's flow
rates are per mm of depth (mm^3/s per mm = mm^2/s).
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# Water and the solids (the paper's values).
RHO, MU = 1000.0, 1.0e-3            # kg/m^3, Pa s
E_MEMBRANE = 2.3e6                  # Pa (nu 0.49; the support: the same E, nu 0.3)
K0 = 4.6e-5 * 1e-6                  # m^2 (4.6e-5 mm^2)
PHI0 = 0.5

# Reconstruction (half model; y = 0 the symmetry plane).
G = dict(
    x_in=-20.0, x_out=40.0, half_height=10.0,  # channel: inflow side, outflow side, wall
    root=(-4.0, 10.0), tip=(3.0, 4.6),        # membrane centreline: quarter ellipse root -> tip
    thickness=1.5, layer=0.1,                 # membrane thickness, roughness layer delta (3 elements)
    support_centre=3.0, support_axes=(3.0, 3.5),  # half-ellipse on the symmetry plane
)
LOADS = dict(
    ambient=10.0,        # kPa, both sides (the paper: "up to a value of 10 kPa")
    ramp=10.0,           # ms to reach it
    closing=2.0,         # kPa, outflow above inflow (blocking direction)
    peaks=[(75.0, 1.25, 4.0), (80.0, 2.5, 4.0)],  # start ms, duration ms, amplitude kPa (inflow)
    open=2.5,            # kPa, inflow above outflow (open direction), constant
)
PAPER = dict(closed_leak=52.4, open_flow=8087.0)  # mm^2/s (mm^3/s per mm of depth)


def membrane_centreline(n=60):
    (xr, yr), (xt, yt) = G["root"], G["tip"]
    th = np.linspace(0, math.pi / 2, n)
    return xr + (xt - xr) * np.sin(th), yt + (yr - yt) * np.cos(th)


def offset(x, y, d):
    tx, ty = np.gradient(x), np.gradient(y)
    s = np.hypot(tx, ty)
    return x + d * ty / s, y - d * tx / s  # to the right of the direction root -> tip


def estimates():
    """The closed-form estimates behind the choices (printed)."""
    L = math.dist(G["root"], G["tip"]) * 1e-3 * 1.15  # arc length of the quarter ellipse, m
    t = G["thickness"] * 1e-3
    dp_open = LOADS["open"] * 1e3
    # Cantilever strip under a uniform pressure difference: tip deflection 1.5 dp L^4 / (E t^3).
    tip = 1.5 * dp_open * L ** 4 / (E_MEMBRANE * t ** 3)
    opening = G["tip"][1] - G["support_axes"][1] - G["thickness"] / 2 - G["layer"] + tip * 1e3
    speed = math.sqrt(2 * dp_open / RHO)
    q_open = 0.6 * opening * 1e-3 * speed * 1e6  # orifice, discharge coefficient 0.6: mm^2/s
    # Closed: Darcy through the layer over the contact length, compressed to porosity ~0.4.
    phi = 0.4
    k = K0 * (phi / PHI0) ** 3 * ((1 - PHI0) / (1 - phi)) ** 2
    dp_c = LOADS["closing"] * 1e3
    q_leak = PAPER["closed_leak"] * 1e-6  # m^2/s
    contact = k * G["layer"] * 1e-3 * dp_c / (MU * q_leak)
    # Dry first bending frequency of the strip (clamped root), and with the water's added mass.
    f_dry = 1.875 ** 2 / (2 * math.pi) * math.sqrt(E_MEMBRANE * t ** 2 / (12 * RHO)) / L ** 2
    added = math.pi * RHO * L / 4 / (RHO * t)  # added mass of a plate in fluid, per its own
    f_wet = f_dry / math.sqrt(1 + added)
    print("membrane arc length %.1f mm, thickness %.1f mm" % (L * 1e3, t * 1e3))
    print("open: tip deflection under %.1f kPa %.1f mm, opening %.1f mm, jet %.2f m/s -> %.0f mm^2/s "
          "(paper %.0f)" % (LOADS["open"], tip * 1e3, opening, speed, q_open, PAPER["open_flow"]))
    print("closed: permeability at porosity %.2f %.2e m^2; the paper's leak %.1f mm^2/s at %.1f kPa "
          "needs a contact length of %.0f um" % (phi, k, PAPER["closed_leak"], LOADS["closing"], contact * 1e6))
    print("membrane bending: %.0f Hz dry, %.0f Hz in water (period %.1f ms); peaks %s ms: impulses"
          % (f_dry, f_wet, 1e3 / f_wet, [p[1] for p in LOADS["peaks"]]))
    print("leak / open flow (paper): %.2f %%" % (100 * PAPER["closed_leak"] / PAPER["open_flow"]))


def inflow_closing(t):
    """Inflow traction (kPa) of the closing case at t (ms); the outflow is ambient + closing."""
    p = LOADS["ambient"] * min(t / LOADS["ramp"], 1.0)
    for start, dur, amp in LOADS["peaks"]:
        if start <= t <= start + dur:
            p += amp * math.sin(math.pi * (t - start) / dur)
    return p


def draw(path):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.4), gridspec_kw={"width_ratios": [1.5, 1]})
    H = G["half_height"]
    ax.plot([G["x_in"], G["x_out"]], [H, H], "k", lw=2)
    ax.plot([G["x_in"], G["x_out"]], [0, 0], "k--", lw=1)
    ax.text(G["x_out"] - 1, 0.4, "symmetry plane (no normal flow)", ha="right", fontsize=8)
    ax.text(G["x_in"] + 0.5, H / 2, r"$\Gamma^{F,N_1}$" + "\ninflow\ntraction", fontsize=9, va="center")
    ax.text(G["x_out"] - 0.5, H / 2, r"$\Gamma^{F,N_2}$" + "\noutflow\ntraction", fontsize=9, va="center", ha="right")
    x, y = membrane_centreline()
    h = G["thickness"] / 2
    xa, ya = offset(x, y, h)
    xb, yb = offset(x, y, -h)
    ax.fill(np.r_[xa, xb[::-1]], np.r_[ya, yb[::-1]], color="#9ecae1", ec="k", lw=0.8, label=r"membrane $\Omega^{S_1}$")
    # The layer on the face toward the support (lower left), over the membrane's lower half and
    # its tip; drawn 4x thicker to be seen.
    half = len(x) // 2
    xl, yl = offset(x, y, h + G["layer"] * 4)
    ax.fill(np.r_[xa[half:], xl[half:][::-1]], np.r_[ya[half:], yl[half:][::-1]], color="#fd8d3c", ec="none",
            label=r"layer $\Omega^P$ (0.1 mm, drawn 4x)")
    ax.fill([xl[-1], xb[-1], xb[-1], xl[-1]], [yl[-1], yb[-1], yb[-1] - G["layer"] * 4, yl[-1] - G["layer"] * 4],
            color="#fd8d3c", ec="none")
    a, b = G["support_axes"]
    th = np.linspace(0, math.pi, 80)
    ax.fill(G["support_centre"] + a * np.cos(th), b * np.sin(th), color="#bdbdbd", ec="k", lw=0.8,
            label=r"support $\Omega^{S_2}$ (fixed on the plane)")
    ax.annotate("smallest constriction", xy=(G["tip"][0], G["support_axes"][1] + 0.25), xytext=(12, 3),
                fontsize=8, arrowprops=dict(arrowstyle="->", lw=0.8))
    ax.annotate("open direction", xy=(30, 7), xytext=(18, 7), fontsize=8, arrowprops=dict(arrowstyle="->"))
    ax.set_aspect("equal")
    ax.set_xlim(G["x_in"] - 1, G["x_out"] + 1)
    ax.set_ylim(-1, H + 1.5)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(loc="lower left", fontsize=7, bbox_to_anchor=(0.0, -0.62), ncol=3)
    ax.set_title("reconstructed half model (the seed lacks fig:ex3)", fontsize=9)
    t = np.linspace(0, 100, 4001)
    bx.plot(t, [inflow_closing(s) for s in t], label="closing: inflow")
    bx.plot(t, [min(s / LOADS["ramp"], 1) * (LOADS["ambient"] + LOADS["closing"]) for s in t], label="closing: outflow")
    bx.plot(t, [min(s / LOADS["ramp"], 1) * (LOADS["ambient"] + LOADS["open"]) for s in t], ":", label="open: inflow")
    bx.plot(t, [min(s / LOADS["ramp"], 1) * LOADS["ambient"] for s in t], ":", label="open: outflow")
    bx.set_xlabel("t (ms)")
    bx.set_ylabel("fluid traction (kPa)")
    bx.legend(fontsize=7)
    bx.set_title("loads (reconstructed amplitudes; times as the paper)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    print("wrote", path)


if __name__ == "__main__":
    estimates()
    here = os.path.dirname(os.path.abspath(__file__))
    draw(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "docs", "images", "valve_reconstruction.png"))
