#!/usr/bin/env python3
"""Issue 14's table: periods (and wall time) per frequency needed by the steady
protocol against the study's 30-period protocol, with each one's amplitude
error against the converged value, rendered from the committed bench outputs.

    tools/steady_table.py BALLAST.txt MULTIMODAL.txt [SPH_REPLAY.txt ...]

BALLAST.txt, MULTIMODAL.txt: `steady_state_bench SCENE --max-periods N`
output (converged value: a long march); SPH_REPLAY.txt: `steady_state_bench
SCENE --replay 60` output (reference: the last 3 of 60 periods). Every
number printed is read from those files.
"""
import sys


def rows(path):
    """The Markdown table rows of a bench output, as lists of cells (header first)."""
    out = []
    for line in open(path):
        if line.startswith("|") and not line.startswith("|---"):
            out.append([c.strip() for c in line.strip().strip("|").split("|")])
    return out


def ode(path, name):
    r = rows(path)
    head, body = r[0], r[1:]
    col = {h: i for i, h in enumerate(head)}
    # Columns by position: the bench prints "error", "periods" and "wall [s]" more than once.
    print(f"\n{name} (`{path}`; converged: a march of N periods with floquet_max^N < 1e-9):\n")
    print("| omega | converged [deg] | N | 30 periods: error | wall [s] | steady protocol (S shooting): periods | error | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for c in body:
        method = "L/X (shooting failed)" if "(nc)" in c[6] else "S"
        print(f"| {c[0]} | {c[1]} | {c[2]} | {c[4]} | {c[5]} | {method} {c[8]} | {c[7]} | {c[9]} |")


def sph(paths):
    print("\nCase-1 SPH, 400 particles (reference: the last 3 of 60 periods; one 60-period march replayed period"
          " by period):\n")
    print("| omega | 60 periods [deg] | 30 periods: error | study early stop: period | error | "
          "extrapolated early stop: period | error | +- [deg] | wall [s] for 60 periods | file |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for p in paths:
        for c in rows(p)[1:]:
            study = c[4] if c[4] != "0" else "none within 60"
            stop = c[7] if c[7] != "0" else "none within 60"
            print(f"| {c[0]} | {c[1]} | {c[3]} | {study} | {c[6]} | {stop} | {c[10]} | {c[9]} | {c[11]} | `{p}` |")


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    print("Periods needed per frequency: the steady protocol (what a sweep runs: for an ODE tank the march of the"
          " ramp and 4 warm-up periods, then shooting; periods = the march's plus the shooting's one-period"
          " integrations) against the study's 30-period protocol, errors against the converged value.")
    ode(argv[1], "Ballast barge")
    ode(argv[2], "Case-1 multimodal tank")
    if len(argv) > 3:
        sph(argv[3:])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
