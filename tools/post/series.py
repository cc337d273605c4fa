"""Monitored time series, one picture per monitor, with its unit."""
import glob
import os

from .figures import plt
from .tables import read_csv
from .units import label


def plot_series(run, written, units):
    for path in sorted(glob.glob(os.path.join(run, "*monitors.csv"))):
        prefix = os.path.basename(path)[: -len("monitors.csv")]
        head, cols = read_csv(path)
        if head is None or len(cols[0]) < 3:
            continue  # a single static step has nothing to plot over time
        t = cols[0]
        for name, values in zip(head[1:], cols[1:]):
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot(t, values, lw=1.5)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(label(name, units.get(name, "?")))
            ax.set_title(f"{prefix}{name} over time")
            ax.grid(alpha=0.3)
            written.save(fig, f"{prefix}{name}.png", f"monitor {prefix}{name} over time")
