#!/usr/bin/python3
"""Plot dam-break surge fronts of build/benchmarks/sph_dambreak.

usage: plot_dambreak.py OUT.png DATA.csv [--ritter A,H] LABEL=front.csv ...

Z/a against T = t sqrt(2 g / a) (g = 9.81 m/s^2): the measured points of
DATA (time_s, front_x_m; '#' lines skipped), each run's front.csv, and
with --ritter the shallow-water front Z/a = 1 + 2 t sqrt(g H) / a.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(argv):
    args = argv[1:]
    if len(args) < 2:
        print(__doc__)
        return 2
    out, data, a, H, series = args[0], args[1], 1.0, None, []
    i = 2
    while i < len(args):
        if args[i] == "--ritter":
            a, H = (float(x) for x in args[i + 1].split(","))
            i += 2
            continue
        series.append(args[i].split("=", 1))
        i += 1
    g = 9.81
    s = math.sqrt(2 * g / a)
    fig, ax = plt.subplots(figsize=(7, 5))
    d = rows(data)
    ax.plot([float(r["time_s"]) * s for r in d], [float(r["front_x_m"]) / a for r in d], "ko",
            label="Koshizuka & Oka (1996)")
    for label, path in series:
        r = rows(path)
        ax.plot([float(x["T"]) for x in r], [float(x["Z_over_a"]) for x in r], lw=1, label=label)
    if H:
        T = [0.05 * k for k in range(80)]
        ax.plot(T, [min(4.0, 1 + 2 * (t / s) * math.sqrt(g * H) / a) for t in T], "k--", lw=0.6,
                label="Ritter (shallow water)")
    ax.set_xlabel("T = t sqrt(2 g / a)")
    ax.set_ylabel("Z / a")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(0.8, 4.2)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
