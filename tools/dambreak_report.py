#!/usr/bin/python3
"""Summarise dam-break runs (build/benchmarks/sph_dambreak) against the measurements.

usage: dambreak_report.py DATA.csv RESULT_DIR ...

For each RESULT_DIR (with comparison.csv and front.csv) prints the worst and
mean relative difference of the front over the measured points before the
far wall (4 m), and the delay of the SPH front (0-0.1 s, 1 ms steps) that
minimises the worst difference, with the worst and mean absolute difference
it leaves: how much of the gap a late start of the experiment's column (the
gate's removal) would explain. Then the front speed once the flow is
established: the least-squares slope of front against time over the measured
points with 0.25 s < t and front < 3.5 m (after the measured front's slow
start, before the far wall slows it), measured and SPH (the SPH front
interpolated at the same times), and their ratio: a speed that agrees with
a position that does not says the gap is an offset in time from the start.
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
    window = [(t, x) for t, x in meas if t > 0.25 and x < 3.5]

    def slope(pts):
        n = len(pts)
        mt, mx = sum(t for t, _ in pts) / n, sum(x for _, x in pts) / n
        return sum((t - mt) * (x - mx) for t, x in pts) / sum((t - mt) ** 2 for t, _ in pts)

    u_meas = slope(window)
    print("run | points | worst | mean | best delay | worst after it | mean abs after it | "
          "front speed measured (m/s) | SPH | SPH / measured")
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
        u_sph = slope([(t, x_at(t)) for t, _ in window])
        print("%s | %d | %.2f %% | %+.2f %% | %.3f s | %.2f %% | %.2f %% | %.2f (%d points, %.3f-%.3f s) | %.2f | %.3f" % (
            folder, len(rel), 100 * max(abs(x) for x in rel), 100 * sum(rel) / len(rel), best[0], 100 * best[1],
            100 * best[2], u_meas, len(window), window[0][0], window[-1][0], u_sph, u_sph / u_meas))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
