#!/usr/bin/env python3
"""The roll and its reduction at chosen frequencies against resolution, as a Markdown table.

    tools/robust_resolution_table.py BALLAST_SWEEP_CSV OMEGA[,OMEGA..] LABEL=SWEEP_CSV [LABEL=SWEEP_CSV ..]

For each frequency (rad/s) and each labelled sweep.csv (e.g. the shipped
robust case-2 scene at 400, 800, 1600 and 3384 particles): the roll
amplitude with its steady method (S shooting, X extrapolated, L last
periods), the reduction against the ballast barge, the change from the
previous label's roll, repairs and failed. A sweep without that frequency
prints nothing for it. Every cell comes from the CSVs (docs/sph.md "Case-2
sweeps with the shipped robust scenes").
"""
import math
import sys

from robust_sweep_table import METHOD, read, reduction  # same folder: the sweep CSV reader and the reduction


def main(argv):
    if len(argv) < 4:
        print(__doc__)
        return 2
    ballast = read(argv[1])
    omegas = [round(float(w), 6) for w in argv[2].split(",")]
    runs = [(a.split("=", 1)[0], read(a.split("=", 1)[1])) for a in argv[3:]]
    print("| omega [rad/s] | run | roll [deg] | reduction | change from the row above | repairs | failed |")
    print("|---|---|---|---|---|---|---|")
    for w in omegas:
        b = float(ballast[w]["roll_amplitude_deg"])
        prev = None
        for label, rows in runs:
            if w not in rows:
                continue
            r = rows[w]
            s = float(r["roll_amplitude_deg"])
            red = reduction(s, b)
            ch = "" if prev is None or math.isnan(s) else f"{100 * (s / prev - 1):+.1f} %"
            roll = "failed" if math.isnan(s) else f"{s:.4f} ({METHOD.get(r['steady_method'], '?')})"
            print(f"| {w:g} | {label} | {roll} | {red} | {ch} | {r.get('sph_repairs', '?')} | {r['failed']} |")
            prev = s
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
