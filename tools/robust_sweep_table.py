#!/usr/bin/env python3
"""Robust-scene SPH sweeps beside the study's, as a Markdown table.

    tools/robust_sweep_table.py BALLAST_SWEEP_CSV ROBUST_SWEEP_CSV STUDY_COMPARE_DIR [STUDY_LABEL]

BALLAST_SWEEP_CSV: the ship without a tank (sweep.csv); ROBUST_SWEEP_CSV: the
sweep of a shipped robust SPH scene (docs/sph.md "Robust defaults");
STUDY_COMPARE_DIR: a `slosh compare` folder whose STUDY_LABEL/sweep.csv
(default sph400) is the same tank with the study's settings. Prints omega,
ballast roll, robust roll with its steady method (S shooting, X extrapolated,
L last periods), the roll reduction, the robust run's repairs and whether it
failed, and the study's roll and reduction. Every cell comes from the CSVs.
"""
import csv
import math
import sys

METHOD = {"1": "S", "2": "X", "0": "L"}


def read(path):
    with open(path, newline="") as f:
        return {round(float(r["omega"]), 6): r for r in csv.DictReader(l for l in f if not l.startswith("#"))}


def reduction(tank, ballast):
    return "" if math.isnan(tank) else f"{100 * (1 - tank / ballast):+.1f} %"


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    ballast, robust = read(argv[1]), read(argv[2])
    study = read(f"{argv[3].rstrip('/')}/{argv[4] if len(argv) > 4 else 'sph400'}/sweep.csv")
    print("| omega [rad/s] | ballast [deg] | robust SPH [deg] | reduction | repairs | failed | study SPH [deg] | reduction |")
    print("|---|---|---|---|---|---|---|---|")
    for w in sorted(robust):
        r, b = robust[w], float(ballast[w]["roll_amplitude_deg"])
        a = float(r["roll_amplitude_deg"])
        s = float(study[w]["roll_amplitude_deg"]) if w in study and study[w].get("failed", "0") == "0" else float("nan")
        print(f"| {w:.2f} | {b:.4f} | {a:.4f} ({METHOD.get(r['steady_method'], '?')}) | {reduction(a, b)} | "
              f"{r['sph_repairs']} | {r['failed']} | {'failed' if math.isnan(s) else f'{s:.4f}'} | {reduction(s, b)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
