#!/usr/bin/env python3
"""The README's design-study table, rendered from a `slosh design` design.csv.

    tools/design_table.py DESIGN.csv

Every other candidate, and the best (bold); failed candidates as one range
row. Each roll figure carries the method behind it (peak_steady_method,
natural_steady_method: S shooting, X extrapolated, L last periods). No number
is typed: every cell comes from the CSV.
"""
import csv
import sys

METHOD = {"1": "S", "2": "X", "0": "L"}


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], newline="") as f:
        rows = list(csv.DictReader(r for r in f if not r.startswith("#")))
    ok = [r for r in rows if r["failed"] == "0"]
    failed = [r for r in rows if r["failed"] == "1"]
    print("| fill depth [m] | liquid mass [kg] | w_tank / w_n | peak roll [deg] | roll at w_n [deg] |")
    print("|---|---|---|---|---|")
    for i, r in enumerate(ok):
        if i % 2 and r["best"] != "1":
            continue
        cells = [f"{float(r['fill_depth']):.4f}", f"{float(r['liquid_mass']):.3f}",
                 f"{float(r['tank_frequency_ratio']):.3f}",
                 f"{float(r['peak_roll_deg']):.3f} ({METHOD.get(r['peak_steady_method'], '?')})",
                 f"{float(r['roll_at_natural_deg']):.3f} ({METHOD.get(r['natural_steady_method'], '?')})"]
        if r["best"] == "1":
            cells = [f"**{c}**" for c in cells]
        print("| " + " | ".join(cells) + " |")
    if failed:
        d = [float(r["fill_depth"]) for r in failed]
        m = [float(r["liquid_mass"]) for r in failed]
        q = [float(r["tank_frequency_ratio"]) for r in failed]
        print(f"| {min(d):.4f}-{max(d):.3f} | {min(m):.2f}-{max(m):.2f} | {min(q):.2f}-{max(q):.2f} | failed | |")
    print()
    print("X: extrapolated from the per-period amplitudes; S: periodic orbit by shooting; "
          "L: max |phi| over the last 3 periods.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
