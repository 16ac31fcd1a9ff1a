#!/usr/bin/env python3
"""Draw forming limit curves from fld.csv (see docs/flc.md).

    python3 tools/plots/plot_fld.py fld.csv fld.png [hill.csv]

One line per temperature and method: the M-K or user-table FLC solid, Hill's
localized-necking line dashed in the same colour (from fld.csv when it has rows with
method "hill", or from the optional second CSV in the same format).  Minor true strain on
x, major on y.  Uses only numpy and matplotlib (Agg backend).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LABELS = {"mk": "M-K", "table": "table", "hill": "Hill 1952"}
STYLES = {"mk": dict(linestyle="-", marker="o", markersize=3),
          "table": dict(linestyle="-", marker="s", markersize=3),
          "hill": dict(linestyle="--")}


def read_curves(path):
    """{(temperature_C, method): (minor array, major array)} in file order."""
    curves = {}
    with open(path, newline="") as handle:
        rows = (line for line in handle if line.strip() and not line.lstrip().startswith("#"))
        for row in csv.DictReader(rows):
            try:
                key = (float(row["temperature_C"]), row.get("method", "table").strip() or "table")
                point = (float(row["minor_strain"]), float(row["major_strain"]))
            except (KeyError, TypeError, ValueError) as error:
                sys.exit(f"{path}: bad row {row}: {error}")
            curves.setdefault(key, []).append(point)
    return {key: tuple(np.array(v) for v in zip(*sorted(points)))
            for key, points in curves.items()}


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    curves = read_curves(argv[1])
    if len(argv) == 4:
        for (temperature, _), value in read_curves(argv[3]).items():
            curves[(temperature, "hill")] = value
    if not curves:
        sys.exit(f"{argv[1]}: no curves")
    temperatures = sorted({t for t, _ in curves})
    colours = plt.get_cmap("viridis")(np.linspace(0.0, 0.85, max(len(temperatures), 1)))
    colour_of = dict(zip(temperatures, colours))

    figure, axes = plt.subplots(figsize=(6.4, 5.0))
    order = {"mk": 0, "table": 1, "hill": 2}
    for (temperature, method) in sorted(curves, key=lambda k: (k[0], order.get(k[1], 3))):
        minor, major = curves[(temperature, method)]
        axes.plot(minor, major, color=colour_of[temperature],
                  label=f"{LABELS.get(method, method)}, {temperature:g} \u00b0C",
                  **STYLES.get(method, {}))
    axes.set_xlabel("minor true strain \u03b5\u2082")
    axes.set_ylabel("major true strain \u03b5\u2081")
    axes.set_title("Forming limit diagram")
    # Towards path ratio -1 the limits grow without bound (no thinning, no neck; M-K reports
    # rho = -1 at its largest strain): frame the curves where the sheet thins noticeably,
    # rho > -0.85, and let the left branch run out of the frame.
    shown = [major[i] for minor, major in curves.values() for i in range(len(major))
             if major[i] > 0 and minor[i] / major[i] > -0.85]
    if shown:
        top = 1.15 * max(shown)
        right = max(max(minor) for minor, _ in curves.values())
        axes.set_xlim(-0.8 * top, max(right, 0.0) + 0.1 * top)
        axes.set_ylim(0.0, top)
    else:
        axes.set_ylim(bottom=0.0)
    axes.grid(True, alpha=0.4)
    axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(argv[2], dpi=150)


if __name__ == "__main__":
    main(sys.argv)
