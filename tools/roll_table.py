#!/usr/bin/env python3
"""The README's roll sweep tables, rendered from a `slosh compare` folder.

    tools/roll_table.py DIR [--names LABEL=NAME,...]

DIR holds compare.csv and, per scene label, LABEL/sweep.csv (what `slosh
compare ... --out DIR` writes). Prints a Markdown table: omega, each scene's
roll_amplitude_deg with the method that produced it (steady_method: S
shooting, X extrapolated, L last periods), and each later scene's roll
reduction against the first. No number is typed: every cell comes from the CSVs.
"""
import csv
import sys

METHOD = {"1": "S", "2": "X", "0": "L"}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(row for row in f if not row.startswith("#")))


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder = argv[1].rstrip("/")
    names = {}
    if len(argv) > 3 and argv[2] == "--names":
        names = dict(kv.split("=", 1) for kv in argv[3].split(","))
    rows = read(folder + "/compare.csv")
    labels = [k[: -len("_roll_amplitude_deg")] for k in rows[0] if k.endswith("_roll_amplitude_deg")]
    sweeps = {l: read(f"{folder}/{l}/sweep.csv") for l in labels}
    head = "| omega [rad/s] |" + "".join(f" {names.get(l, l)} [deg] |" for l in labels)
    head += "".join(f" roll reduction, {names.get(l, l)} |" for l in labels[1:])
    print(head)
    print("|---|" + "---|" * (2 * len(labels) - 1))
    for i, r in enumerate(rows):
        cells = [f" {float(r['omega']):.2f} |"]
        for l in labels:
            s = sweeps[l][i]
            assert abs(float(s["omega"]) - float(r["omega"])) < 1e-12, "compare.csv and sweep.csv rows differ"
            cells.append(f" {float(r[l + '_roll_amplitude_deg']):.4f} ({METHOD[s['steady_method']]}) |")
        for l in labels[1:]:
            cells.append(f" {100 * float(r[l + '_reduction']):+.1f} % |")
        print("|" + "".join(cells))
    print()
    print("S: periodic orbit by shooting; X: extrapolated from the per-period amplitudes; "
          "L: max |phi| over the last 3 periods (the study's protocol).")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
