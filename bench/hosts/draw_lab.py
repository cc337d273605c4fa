#!/usr/bin/python3
"""Draws docs/images/hosts_lab.png: the lab the host tests build (tests/hosts/hosts_lab.py)."""
import os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import FancyBboxPatch

fig, ax = plt.subplots(figsize=(9, 4.6))
ax.set_xlim(0, 10); ax.set_ylim(0, 5.2); ax.axis("off")

def box(x, y, w, h, title, lines, color):
    ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.05", fc=color, ec="k", lw=1))
    ax.text(x + w / 2, y + h - 0.25, title, ha="center", va="top", fontsize=10, weight="bold")
    for i, l in enumerate(lines):
        ax.text(x + 0.12, y + h - 0.62 - 0.3 * i, l, ha="left", va="top", fontsize=8, family="monospace")

box(0.2, 2.7, 3.0, 2.2, "h0  198.51.100.1", ["orchestrator", "  ssh / mpirun sessions", "  keys made per run", "  results gathered here", "(participants without host:)"], "#e8f0fe")
box(3.6, 2.7, 3.0, 2.2, "h1  198.51.100.2", ["sshd (lab keys)", "fluid", "  ROUTER 127.0.0.1 (plain)", "  ROUTER 198.51.100.2 (CURVE)", "  DDS on 198.51.100.2"], "#e6f4ea")
box(7.0, 2.7, 2.8, 2.2, "h2  198.51.100.3", ["sshd (lab keys)", "solid", "  own workdir (gathered)", "  CURVE socket, ZAP door", "  DDS peers: all hosts"], "#e6f4ea")
box(7.0, 0.2, 2.8, 1.5, "h3  198.51.100.4", ["rogue client", "  no keys / own keys:", "  refused, logged"], "#fce8e6")
box(3.6, 0.5, 3.0, 1.0, "bridge br0 (namespace of its own)", ["veth pairs; no interface in the", "machine's own namespace"], "#f1f3f4")
for x in (1.7, 5.1, 8.4):
    ax.annotate("", xy=(5.1, 1.5), xytext=(x, 2.7), arrowprops=dict(arrowstyle="-", lw=1.2))
ax.annotate("", xy=(6.6, 1.0), xytext=(7.0, 1.0), arrowprops=dict(arrowstyle="-", lw=1.2))
ax.text(6.8, 4.05, "CURVE", ha="center", fontsize=8, color="tab:green")
ax.annotate("", xy=(7.0, 3.8), xytext=(6.6, 3.8),
            arrowprops=dict(arrowstyle="<->", lw=1.5, color="tab:green"))
ax.text(5.0, 5.05, "The lab a host test builds (tests/hosts/hosts_lab.py); TEST-NET-2 addresses, never routed",
        ha="center", fontsize=9)
fig.tight_layout()
fig.savefig(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "images", "hosts_lab.png"), dpi=110)
