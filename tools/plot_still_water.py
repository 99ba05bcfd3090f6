#!/usr/bin/python3
"""Plot still-water runs of build/benchmarks/sph_still_water.

usage: plot_still_water.py OUT.png [--title TEXT] LABEL=FILE ...

Each FILE is the CSV the benchmark prints (comment lines start with '#').
Two panels against time: the mean bottom pressure over rho0 g d (the
vertical force of the walls on the liquid per unit breadth) and the largest
particle speed (spurious currents), one line per LABEL.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return [float(r["t"]) for r in rows], [float(r["p_mean_ratio"]) for r in rows], \
        [float(r["max_speed"]) for r in rows]


def main(argv):
    args = argv[1:]
    if not args:
        print(__doc__)
        return 2
    out, title, series = args[0], None, []
    i = 1
    while i < len(args):
        if args[i] == "--title":
            title = args[i + 1]
            i += 2
            continue
        label, path = args[i].split("=", 1)
        series.append((label, read(path)))
        i += 1
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for label, (t, p, v) in series:
        ax1.plot(t, p, label=label, lw=0.8)
        ax2.semilogy(t, v, label=label, lw=0.8)
    ax1.axhline(1.0, color="k", lw=0.5)
    ax1.set_ylabel("mean bottom pressure / rho0 g d")
    ax2.set_ylabel("max speed [m/s]")
    ax2.set_xlabel("t [s] (after the settling phase)")
    ax1.legend(fontsize=8)
    if title:
        ax1.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
