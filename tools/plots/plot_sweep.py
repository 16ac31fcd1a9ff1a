#!/usr/bin/env python3
"""Plots of an `hgmf sweep`: the process window over the varied keys and every summary scalar
against every varied key.

    python3 tools/plots/plot_sweep.py sweep.csv [--out DIR]

sweep.csv: one row per case; first the varied keys (columns named by the case key, with a
dot: `process.temperature`; numbers, or words such as `coupling.scheme`), then the summary.json scalars (forming_height_mm,
punch_force_max_kN, ..., fracture_predicted, fracture_zone, fracture_forming_height_mm, ...)
and `status` (ok / failed).  Writes into --out (default: the CSV's folder):
  sweep_window.png        safe (circle) or fracture (cross, coloured by zone) per case; with
                          one varied key against the forming height, with two or more a grid
                          for each pair of keys, the forming height written beside each case;
  sweep_vs_<key>.png      each numeric summary scalar against that key (one line per value of
                          another varied key), dots in '<key>' replaced by '_'.
"""
import argparse
import itertools
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import plot_common as pc  # noqa: E402
from plot_common import np, plt  # noqa: E402

ZONES = ["bottom", "bottom-fillet", "cone", "die-fillet", "flange"]
ZONE_COLOURS = dict(zip(ZONES, ["C0", "C1", "C3", "C4", "C5"]))
NOT_SCALARS = {"status", "fracture_predicted", "fracture_zone", "coupling", "particles",
               "elements"}
UNITS = {"_mm": "mm", "_kN": "kN", "_s": "s", "_C": "°C", "_MPa": "MPa"}


# Varied keys whose values are words (coupling.scheme = staggered, concurrent): their values
# are plotted at positions 0, 1, ... and the axis ticks carry the words.
CATEGORIES = {}


def encode_categories(table, keys):
    for key in keys:
        if not isinstance(table[key], np.ndarray):
            words = list(dict.fromkeys(table[key]))  # in the order of the sweep
            CATEGORIES[key] = words
            table[key] = np.array([words.index(word) for word in table[key]], dtype=float)


def shown(key, value) -> str:
    return CATEGORIES[key][int(value)] if key in CATEGORIES else f"{value:g}"


def key_axis(ax, key, axis="x"):
    """Label an axis with a varied key; word-valued keys get their words as ticks."""
    (ax.set_xlabel if axis == "x" else ax.set_ylabel)(key)
    if key in CATEGORIES:
        positions = range(len(CATEGORIES[key]))
        if axis == "x":
            ax.set_xticks(positions, CATEGORIES[key])
        else:
            ax.set_yticks(positions, CATEGORIES[key])


def label_of(name: str) -> str:
    """'punch_force_max_kN' -> 'punch force max (kN)'."""
    for suffix, unit in UNITS.items():
        if name.endswith(suffix):
            return f"{name[:-len(suffix)].replace('_', ' ')} ({unit})"
    return name.replace("_", " ")


def cases_of(table):
    """Per case: status, fracture flag and zone."""
    n = pc.n_rows(table)
    status = table.get("status", ["ok"] * n)
    status = ["ok" if isinstance(s, float) else s.strip().lower() or "ok" for s in status]
    predicted = table.get("fracture_predicted", [False] * n)
    zones = table.get("fracture_zone", [""] * n)
    zones = ["" if isinstance(z, float) else z.strip() for z in zones]
    return status, [pc.is_true(p) for p in predicted], zones


def window_markers(ax, xs, ys, status, fracture, zones, heights):
    """Safe, fracture (by zone) and failed cases, with legend entries once each."""
    seen = set()
    annotations = heights if heights is not None else itertools.repeat(math.nan)
    for x, y, s, f, z, h in zip(xs, ys, status, fracture, zones, annotations):
        if s != "ok":
            kind, style = "run failed", dict(marker="s", color="0.6", s=70)
        elif f:
            kind = f"fracture: {z or 'zone unknown'}"
            style = dict(marker="X", color=ZONE_COLOURS.get(z, "k"), s=110)
        else:
            kind, style = "safe", dict(marker="o", color="C2", s=80)
        ax.scatter([x], [y], label=None if kind in seen else kind, edgecolor="k", lw=0.6, zorder=3,
                   **style)
        seen.add(kind)
        if s == "ok" and not math.isnan(h):
            ax.annotate(f"H={h:.3g}", (x, y), textcoords="offset points", xytext=(7, 5), fontsize=7)


def plot_window(table, keys, out, written):
    status, fracture, zones = cases_of(table)
    height = table.get("forming_height_mm")
    height = height if isinstance(height, np.ndarray) else np.full(pc.n_rows(table), np.nan)
    if len(keys) == 1:
        fig, ax = plt.subplots()
        shown = np.where(np.isnan(height), 0.0, height)
        window_markers(ax, table[keys[0]], shown, status, fracture, zones, None)
        fracture_height = table.get("fracture_forming_height_mm")
        if isinstance(fracture_height, np.ndarray):
            order = np.argsort(table[keys[0]])
            ax.plot(table[keys[0]][order], fracture_height[order], "r:", lw=1.0,
                    label="fracture forming height")
        ax.legend(loc="best")
        key_axis(ax, keys[0])
        ax.set_ylabel("forming height H (mm)")
        ax.set_title("Process window: safe or fracture per case")
    else:
        pairs = list(itertools.combinations(keys, 2))
        fig, axes = plt.subplots(1, len(pairs), figsize=(7.0 * len(pairs), 5.2), squeeze=False)
        for ax, (x_key, y_key) in zip(axes[0], pairs):
            window_markers(ax, table[x_key], table[y_key], status, fracture, zones, height)
            key_axis(ax, x_key)
            key_axis(ax, y_key, "y")
            ax.set_title(f"Process window over {x_key} and {y_key}")
            ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
            ax.margins(0.15)
    pc.save(fig, out, "sweep_window.png", written)


def plot_scalars(table, keys, out, written):
    scalars = [name for name, values in table.items()
               if name not in keys and name not in NOT_SCALARS and isinstance(values, np.ndarray)
               and not np.all(np.isnan(values))]
    if not scalars:
        return
    status, _, _ = cases_of(table)
    ok = np.array([s == "ok" for s in status])
    for key in keys:
        others = [other for other in keys if other != key]
        group_key = others[0] if others else None
        groups = np.unique(table[group_key][ok]) if group_key else [None]
        columns = min(3, len(scalars))
        rows = math.ceil(len(scalars) / columns)
        fig, axes = plt.subplots(rows, columns, figsize=(4.4 * columns, 3.3 * rows), squeeze=False)
        for ax, name in zip(axes.flat, scalars):
            for index, group in enumerate(groups):
                selected = ok if group is None else ok & (table[group_key] == group)
                order = np.argsort(table[key][selected])
                ax.plot(table[key][selected][order], table[name][selected][order], "o-",
                        color=f"C{index % 10}", ms=4, lw=1.2,
                        label=None if group is None else f"{group_key} = {shown(group_key, group)}")
            key_axis(ax, key)
            ax.set_ylabel(label_of(name))
            if group_key:
                ax.legend(fontsize=7, loc="best")
        for ax in axes.flat[len(scalars):]:
            ax.set_visible(False)
        fig.suptitle(f"Summary of each case against {key}")
        fig.tight_layout()
        pc.save(fig, out, f"sweep_vs_{key.replace('.', '_')}.png", written)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    args = parser.parse_args()
    table = pc.read_table(args.sweep, ("status",))
    keys = [name for name in table if "." in name]
    if not keys:
        raise pc.PlotInputError(f"{args.sweep}: no varied key (a column named like "
                                "process.temperature)")
    encode_categories(table, keys)
    if pc.n_rows(table) == 0:
        raise pc.PlotInputError(f"{args.sweep}: no cases")
    out = args.out or args.sweep.parent
    written = []
    plot_window(table, keys, out, written)
    plot_scalars(table, keys, out, written)
    return written


if __name__ == "__main__":
    pc.run_main(main)
