#!/usr/bin/python3
"""Plot the roll spectrum of sea-state runs beside the wave spectrum.

usage: plot_seastate.py OUT.png [--title TEXT] [LABEL=]seastate.h5 [...]

Left: the Welch roll spectrum of every file (mean over its seeds, deg^2 s/rad),
with its roll std and significant roll in the legend. Right: the target wave
spectrum S(w) of the first file and its Welch estimate from the records. The
HDF5 datasets are read with h5dump (HDF5's command-line tools), so no Python
HDF5 package is needed.
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / 3.141592653589793


def dataset(path, name):
    """The values of one double dataset (h5dump -y -o: values only)."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "v.txt")
        subprocess.run(["h5dump", "-y", "-w", "0", "-d", name, "-o", out, path],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            text = f.read()
    return [float(v) for v in text.replace("\n", ",").split(",") if v.strip()]


def attribute(path, name):
    """A scalar double attribute of the root group."""
    r = subprocess.run(["h5dump", "-a", "/" + name, path], check=True, capture_output=True, text=True)
    for line in r.stdout.splitlines():
        line = line.strip()
        if line.startswith("(0):"):
            return float(line.split(":", 1)[1])
    raise ValueError("no attribute %s in %s" % (name, path))


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, args = argv[1], argv[2:]
    title = None
    if args[0] == "--title":
        title, args = args[1], args[2:]
    fig, (ax_r, ax_w) = plt.subplots(1, 2, figsize=(11, 4.2))
    for spec in args:
        label, path = spec.split("=", 1) if "=" in spec else (os.path.basename(os.path.dirname(spec)) or spec, spec)
        w = dataset(path, "/roll_spectrum/omega")
        s = [v * DEG * DEG for v in dataset(path, "/roll_spectrum/density")]
        std = subprocess.run(["h5dump", "-a", "/statistics/roll_std_pooled_deg", path], check=True,
                             capture_output=True, text=True).stdout
        sd = float([ln for ln in std.splitlines() if ln.strip().startswith("(0):")][0].split(":", 1)[1])
        ax_r.plot(w, s, label="%s: std %.3g deg, significant %.3g deg" % (label, sd, 4 * sd))
    first = args[0].split("=", 1)[-1]
    ax_w.plot(dataset(first, "/wave_spectrum/omega"), dataset(first, "/wave_spectrum/density"), "k-",
              label="target S(w), Hs %.3g m, Tp %.3g s" % (attribute(first, "hs"), attribute(first, "tp")))
    ax_w.plot(dataset(first, "/wave_spectrum/welch_omega"), dataset(first, "/wave_spectrum/welch_density"), "C1--",
              label="Welch estimate of the records")
    lo, hi = attribute(first, "band_low"), attribute(first, "band_high")
    ax_r.set_ylim(0, 1.35 * ax_r.get_ylim()[1])
    for ax in (ax_r, ax_w):
        ax.set_xlim(0.8 * lo, min(hi, 2.5 * lo))
        ax.set_xlabel("omega [rad/s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    ax_r.set_ylabel("roll spectrum [deg^2 s/rad]")
    ax_w.set_ylabel("wave spectrum [m^2 s/rad]")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main(sys.argv)
