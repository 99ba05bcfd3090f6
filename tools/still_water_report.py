#!/usr/bin/python3
"""Summarise still-water runs (build/benchmarks/sph_still_water) as a table.

usage: still_water_report.py LABEL=FILE ...

Per run: the mean and the worst sample of the mean bottom pressure over
rho0 g d, the largest speed over the whole run and over its second half, the
Shepard pressure at mid-bottom over rho0 g d (mean of the second half), the
repairs and exclusions at the end, and the fluid density range.
"""
import csv
import sys


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    print("run | samples | mean p/rho0gd | worst sample | max speed | max speed, 2nd half | "
          "Shepard mid-bottom, 2nd half | repairs + excluded | rho/rho0 range")
    for spec in argv[1:]:
        label, path = spec.split("=", 1)
        with open(path) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        p = [float(r["p_mean_ratio"]) for r in rows]
        v = [float(r["max_speed"]) for r in rows]
        c = [float(r["p_centre_ratio"]) for r in rows]
        half = len(rows) // 2
        print("%s | %d | %.4f | %.2f %% | %.3g m/s | %.3g m/s | %.3f | %d | %.5f-%.5f" % (
            label, len(rows), sum(p) / len(p), 100 * max(abs(x - 1) for x in p), max(v), max(v[half:]),
            sum(c[half:]) / len(c[half:]), int(rows[-1]["repairs"]) + int(rows[-1]["excluded"]),
            min(float(r["rho_min_ratio"]) for r in rows), max(float(r["rho_max_ratio"]) for r in rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
