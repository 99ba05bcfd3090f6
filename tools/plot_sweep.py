#!/usr/bin/python3
"""Plot roll amplitude against wave frequency from one or more sweep.csv files.

usage: plot_sweep.py OUT.png LABEL=DIR/sweep.csv [LABEL=DIR/sweep.csv ...]
Frequencies whose `periodic` flag is 0 are drawn as open markers.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return ([float(r["omega"]) for r in rows], [float(r["roll_amplitude_deg"]) for r in rows],
            [r["periodic"] == "1" for r in rows])


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for spec in argv[2:]:
        label, _, path = spec.partition("=")
        w, a, periodic = read(path)
        line, = ax.plot(w, a, "-", label=label)
        ax.plot([x for x, p in zip(w, periodic) if p], [y for y, p in zip(a, periodic) if p], "o",
                color=line.get_color())
        ax.plot([x for x, p in zip(w, periodic) if not p], [y for y, p in zip(a, periodic) if not p], "o",
                mfc="none", color=line.get_color())
    ax.set_xlabel("wave frequency omega [rad/s]")
    ax.set_ylabel("steady roll amplitude [deg]")
    ax.set_title("Reference barge, s_w = 7.35e-3 (open marker: not periodic within tolerance)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(argv[1], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
