#!/usr/bin/python3
"""Summarise dam-break runs (build/benchmarks/sph_dambreak) against the measurements.

usage: dambreak_report.py DATA.csv RESULT_DIR ...

For each RESULT_DIR (with comparison.csv and front.csv) prints the worst and
mean relative difference of the front over the measured points before the
far wall (4 m), and the delay of the SPH front (0-0.1 s, 1 ms steps) that
minimises the worst difference, with the worst and mean absolute difference
it leaves: how much of the gap a late start of the experiment's column (the
gate's removal) would explain.
"""
import csv
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    d = rows(argv[1])
    meas = [(float(r["time_s"]), float(r["front_x_m"])) for r in d if float(r["front_x_m"]) < 4.0]
    print("run | points | worst | mean | best delay | worst after it | mean abs after it")
    for folder in argv[2:]:
        c = rows(folder + "/comparison.csv")
        rel = [float(r["relative_difference"]) for r in c]
        f = rows(folder + "/front.csv")
        ts, xs = [float(r["t_s"]) for r in f], [float(r["front_m"]) for r in f]

        def x_at(t):
            if t <= ts[0]:
                return xs[0]
            for k in range(1, len(ts)):
                if ts[k] >= t:
                    w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
                    return (1 - w) * xs[k - 1] + w * xs[k]
            return xs[-1]

        best = None
        for i in range(101):
            delay = 0.001 * i
            errs = [abs(x_at(t - delay) / x - 1) for t, x in meas]
            if best is None or max(errs) < best[1]:
                best = (delay, max(errs), sum(errs) / len(errs))
        print("%s | %d | %.2f %% | %+.2f %% | %.3f s | %.2f %% | %.2f %%" % (
            folder, len(rel), 100 * max(abs(x) for x in rel), 100 * sum(rel) / len(rel), best[0], 100 * best[1],
            100 * best[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
