"""Reading slosh result tables (sweep.csv, compare.csv, forced.csv) for the plotting tools."""
import csv
import os


def labelled_table(spec):
    """LABEL=FILE or FILE (labelled by its folder) -> (label, rows as dicts); '#' lines skipped."""
    label, sep, path = spec.partition("=")
    if not sep:
        label, path = os.path.basename(os.path.dirname(os.path.abspath(spec))), spec
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return label, rows
