#!/usr/bin/env python3
"""A robust-scene forced-rig run beside the study's, as a Markdown table.

    tools/robust_forced_table.py ROBUST_FORCED_CSV STUDY_FORCED_CSV

Both are forced.csv files of the same tank and frequencies (the shipped
robust scene, docs/sph.md "Robust defaults", and the study's settings).
Prints omega, the robust run's first-harmonic moment amplitude and phase lag
(with its steady method: X extrapolated, L last periods, S shooting) and
whether it failed, then the study's amplitude and phase lag. Every cell
comes from the CSVs.
"""
import csv
import sys

METHOD = {"1": "S", "2": "X", "0": "L"}


def read(path):
    with open(path, newline="") as f:
        return {round(float(r["omega"]), 4): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    robust, study = read(argv[1]), read(argv[2])
    print("| omega [rad/s] | robust M_a [N m] | robust eps [deg] | failed | study M_a [N m] | study eps [deg] |")
    print("|---|---|---|---|---|---|")
    for w in sorted(robust):
        r, s = robust[w], study.get(w)
        m = METHOD.get(r.get("steady_method", ""), "?")
        st = f"{float(s['moment_amplitude']):.3f} | {float(s['phase_lag_deg']):.1f}" if s else "- | -"
        print(f"| {w:.3f} | {float(r['moment_amplitude']):.3f} ({m}) | {float(r['phase_lag_deg']):.1f} | "
              f"{r.get('failed', '0')} | {st} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
