#!/usr/bin/env python3
"""Plots of a sweep directory (docs/sweep.md): reads DIR/summary.h5 (or DIR/summary.csv) and writes
PNG figures into DIR/plots/:

  significant_force_vs_speed.png     significant force against speed, one line per wave height (hs),
                                     one panel per floe size and concentration
  median_floes_vs_concentration.png  median floe count per region against concentration, one line
                                     per floe size, one panel per region

Any sweep works: a figure whose columns are missing is skipped with a message, and missing grouping
columns (hs, floe_size, concentration) just mean one line or one panel. Failed or pending cases
(empty statistics) are left out. Run with the Debian python: /usr/bin/python3 tools/plot_sweep.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_summary(directory):
    """Columns as numpy arrays: floats where every value parses, strings otherwise."""
    h5 = os.path.join(directory, "summary.h5")
    columns = {}
    if os.path.exists(h5):
        import h5py

        with h5py.File(h5, "r") as f:
            for name in f.keys():
                data = f[name][()]
                if data.dtype.kind == "S":
                    data = np.array([x.decode() for x in data])
                columns[name] = data
        return columns
    with open(os.path.join(directory, "summary.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    for name in rows[0].keys() if rows else []:
        values = [r[name] for r in rows]
        try:
            columns[name] = np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            columns[name] = np.array(values)
    return columns


def numeric(columns, name):
    c = columns.get(name)
    return c is not None and c.dtype.kind == "f"


def groups(columns, name, mask):
    """The distinct values of a grouping column among the masked rows ([None] if it is absent)."""
    if name not in columns:
        return [None]
    return sorted(set(columns[name][mask].tolist()))


def select(columns, mask, name, value):
    return mask if value is None else mask & (columns[name] == value)


def label(name, value, unit=""):
    return "" if value is None else f"{name} = {value:g}{unit}" if isinstance(value, float) else f"{name} = {value}"


def force_vs_speed(columns, out):
    if not (numeric(columns, "speed") and numeric(columns, "significant_force")):
        return "skipped significant_force_vs_speed.png (needs speed and significant_force columns)"
    ok = np.isfinite(columns["significant_force"])
    if not ok.any():
        return "skipped significant_force_vs_speed.png (no finished case)"
    sizes, concs = groups(columns, "floe_size", ok), groups(columns, "concentration", ok)
    # One row of panels per floe size, one column per concentration.
    fig, axes = plt.subplots(len(sizes), len(concs), figsize=(4.5 * len(concs), 3.8 * len(sizes)), squeeze=False)
    for ax, (size, conc) in zip(axes.flat, [(s, c) for s in sizes for c in concs]):
        m = select(columns, select(columns, ok, "floe_size", size), "concentration", conc)
        for hs in groups(columns, "hs", m):
            mm = select(columns, m, "hs", hs)
            order = np.argsort(columns["speed"][mm])
            ax.plot(columns["speed"][mm][order], columns["significant_force"][mm][order] / 1e3, "o-",
                    label=label("Hs", hs, " m") or "all")
        ax.set_title(", ".join(t for t in (label("floe size", size, " m"), label("concentration", conc)) if t) or "all cases")
        ax.set_xlabel("speed (m/s)")
        ax.set_ylabel("significant force (kN)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "significant_force_vs_speed.png"), dpi=100)
    plt.close(fig)
    return "wrote significant_force_vs_speed.png"


def floes_vs_concentration(columns, out):
    regions = [n for n in columns if n.startswith("median_floes_") and numeric(columns, n)]
    if not (regions and numeric(columns, "concentration")):
        return "skipped median_floes_vs_concentration.png (needs concentration and median_floes_<region> columns)"
    fig, axes = plt.subplots(1, len(regions), figsize=(4.5 * len(regions), 3.8), squeeze=False)
    for ax, region in zip(axes[0], regions):
        ok = np.isfinite(columns[region])
        for size in groups(columns, "floe_size", ok):
            m = select(columns, ok, "floe_size", size)
            conc = columns["concentration"][m]
            xs = sorted(set(conc.tolist()))
            # Several cases (speeds, wave heights) share a concentration: their mean.
            ys = [np.mean(columns[region][m][conc == x]) for x in xs]
            ax.plot(xs, ys, "o-", label=label("floe size", size, " m") or "all")
        ax.set_title(region[len("median_floes_"):])
        ax.set_xlabel("concentration")
        ax.set_ylabel("median floe count")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "median_floes_vs_concentration.png"), dpi=100)
    plt.close(fig)
    return "wrote median_floes_vs_concentration.png"


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 2 if len(argv) != 2 else 0
    directory = argv[1]
    if not (os.path.exists(os.path.join(directory, "summary.h5")) or os.path.exists(os.path.join(directory, "summary.csv"))):
        print(f"plot_sweep.py: {directory}: no summary.h5 or summary.csv (run icesim sweep first)", file=sys.stderr)
        return 2
    columns = read_summary(directory)
    out = os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    for message in (force_vs_speed(columns, out), floes_vs_concentration(columns, out)):
        print(f"plot_sweep.py: {message}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
