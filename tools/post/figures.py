"""Saving figures, and plots/index.json: what every picture shows (title, axes, their scales), so
that a reader or a test knows what was drawn without opening the PNG."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the plotting modules take plt from here)


class Written:
    """The files the post-processing wrote, with the index of its figures."""

    def __init__(self, run):
        self.run = run
        self.files = []
        self.figures = []

    def save(self, fig, name, what):
        out = os.path.join(self.run, "plots", name)
        if fig.get_layout_engine() is None:
            fig.tight_layout()
        fig.savefig(out, dpi=110)
        axes = []
        for ax in fig.axes:
            if ax.get_label() == "<colorbar>":
                continue
            axes.append({"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                         "xscale": ax.get_xscale(), "yscale": ax.get_yscale(),
                         "lines": len(ax.get_lines()), "labels": [t.get_text() for t in ax.texts]})
        self.figures.append({"file": name, "what": what, "axes": axes})
        plt.close(fig)
        self.files.append(out)

    def add(self, path):
        self.files.append(path)

    def write_index(self):
        with open(os.path.join(self.run, "plots", "index.json"), "w") as f:
            json.dump({"figures": self.figures}, f, indent=1)
