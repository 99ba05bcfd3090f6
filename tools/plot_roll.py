#!/usr/bin/python3
"""Plot steady roll amplitude against wave frequency.

usage: plot_roll.py OUT.png [--title TEXT] FILE [LABEL=FILE ...]

FILE is a `slosh compare` table (compare.csv: every LABEL_roll_amplitude_deg
column is drawn, and LABEL_reduction columns, if any, in a second panel as the
roll reduction 1 - phi/phi_first) or a `slosh sweep` table (sweep.csv: one
curve, labelled LABEL or by its folder). Points whose `periodic` flag is 0 are
drawn as open markers.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from result_tables import labelled_table  # noqa: E402


def curves(spec):
    label, rows = labelled_table(spec)
    w = [float(r["omega"]) for r in rows]
    amp, red = [], []
    if "roll_amplitude_deg" in rows[0]:
        amp.append((label, [float(r["roll_amplitude_deg"]) for r in rows], [r["periodic"] == "1" for r in rows]))
    for key in rows[0]:
        if key.endswith("_roll_amplitude_deg"):
            name = key[: -len("_roll_amplitude_deg")]
            amp.append((name, [float(r[key]) for r in rows], [r[name + "_periodic"] == "1" for r in rows]))
        if key.endswith("_reduction"):
            red.append((key[: -len("_reduction")], [100 * float(r[key]) for r in rows]))
    return w, amp, red


def main(argv):
    args = argv[1:]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out, args = args[0], args[1:]
    title = "Roll response in regular beam waves"
    if args and args[0] == "--title":
        title, args = args[1], args[2:]
    data = [curves(s) for s in args]
    with_red = any(red for _, _, red in data)
    fig, axes = plt.subplots(2 if with_red else 1, 1, figsize=(7, 7 if with_red else 4.5), sharex=True,
                             squeeze=False)
    ax = axes[0][0]
    for w, amp, _ in data:
        for name, a, periodic in amp:
            line, = ax.plot(w, a, "-", label=name)
            ax.plot([x for x, p in zip(w, periodic) if p], [y for y, p in zip(a, periodic) if p], "o",
                    color=line.get_color())
            ax.plot([x for x, p in zip(w, periodic) if not p], [y for y, p in zip(a, periodic) if not p], "o",
                    mfc="none", color=line.get_color())
    ax.set_ylabel("steady roll amplitude [deg]")
    ax.set_title(title + "\n(open marker: not periodic within tolerance)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend()
    if with_red:
        ax2 = axes[1][0]
        for w, _, red in data:
            for name, r in red:
                ax2.plot(w, r, "o-", label=name)
        ax2.axhline(0, color="k", lw=0.8)
        ax2.set_ylabel("roll reduction 1 - phi/phi_ref [%]")
        ax2.grid(True, alpha=0.3)
        ax2.legend()
    axes[-1][0].set_xlabel("wave frequency omega [rad/s]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
