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
  sweep_limit.png         (a sweep with --to-fracture) the process window as the limit height
                          H_max of each case: with one varied key H_max against it (a cross
                          coloured by zone where the part tears, a triangle where it did not
                          tear and H_max is only a lower bound); with two or more a map over
                          the first two keys, each cell coloured by H_max and labelled with it,
                          the zone or what stopped the run;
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
               "elements", "limited_by"}
# What stopped a case that did not tear (summary.json's limited_by), as the map writes it.
LIMIT_WORDS = {"cone_depth": ">= cone depth", "max_punch_force": ">= force limit",
               "max_stroke": ">= stroke limit", "forming_height": ">= target H",
               "drawn_out": "drawn out of the holder"}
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


def limit_of(table):
    """Per case: H_max (nan where unknown) and the label of what limits it."""
    n = pc.n_rows(table)
    heights = table.get("limit_forming_height_mm")
    heights = heights if isinstance(heights, np.ndarray) else np.full(n, np.nan)
    by = table.get("limited_by", [""] * n)
    by = ["" if isinstance(b, float) else b.strip() for b in by]
    status, _, zones = cases_of(table)
    labels = []
    for s, b, z in zip(status, by, zones):
        if s != "ok":
            labels.append(s)
        elif b == "fracture":
            labels.append(z or "fracture")
        else:
            labels.append(LIMIT_WORDS.get(b, b))
    return heights, by, labels, status


def plot_limit(table, keys, out, written):
    """The process window of a --to-fracture sweep: H_max over the varied keys."""
    if "limit_forming_height_mm" not in table or "limited_by" not in table:
        return
    heights, by, labels, status = limit_of(table)
    if np.all(np.isnan(heights)):
        return
    torn = np.array([b == "fracture" for b in by])
    drawn_out = np.array([b == "drawn_out" for b in by])
    ok = np.array([s == "ok" for s in status]) & ~np.isnan(heights)
    if len(keys) == 1:
        x = table[keys[0]]
        fig, ax = plt.subplots()
        order = np.argsort(x)
        ax.plot(x[order][ok[order]], heights[order][ok[order]], "-", color="0.6", lw=1.0, zorder=1)
        seen = set()
        for xi, hi, t, d, good, label in zip(x, heights, torn, drawn_out, ok, labels):
            if not good:
                continue
            # A fracture and a blank drawn out of the holder are limits; the rest are bounds.
            kind = (f"tears: {label}" if t else label if d else f"no fracture ({label})")
            style = (dict(marker="X", color=ZONE_COLOURS.get(label, "k"), s=110) if t else
                     dict(marker="s", color=ZONE_COLOURS["flange"], s=90) if d else
                     dict(marker="^", color="C2", s=90))
            ax.scatter([xi], [hi], label=None if kind in seen else kind, edgecolor="k", lw=0.6,
                       zorder=3, **style)
            seen.add(kind)
        key_axis(ax, keys[0])
        ax.set_ylabel("limit forming height H_max (mm)")
        ax.set_title("Process window: how deep the part can be formed")
        ax.legend(loc="best", fontsize=8)
    else:
        x_key, y_key = keys[0], keys[1]
        xs, ys = np.unique(table[x_key]), np.unique(table[y_key])
        grid = np.full((len(ys), len(xs)), np.nan)
        text = [["" for _ in xs] for _ in ys]
        for row in range(pc.n_rows(table)):
            i = int(np.searchsorted(ys, table[y_key][row]))
            j = int(np.searchsorted(xs, table[x_key][row]))
            if ok[row]:
                grid[i, j] = heights[row]
            # With more than two varied keys a cell shows the last case that falls in it.
            h = f"{heights[row]:.1f}" if ok[row] else ""
            text[i][j] = f"{h}\n{labels[row]}" if h else labels[row]
        fig, ax = plt.subplots(figsize=(1.6 * len(xs) + 3.0, 1.0 * len(ys) + 2.5))
        image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap="viridis",
                          aspect="auto")
        ax.grid(False)
        fig.colorbar(image, ax=ax, label="limit forming height H_max (mm)")
        for i in range(len(ys)):
            for j in range(len(xs)):
                ax.text(j, i, text[i][j], ha="center", va="center", fontsize=7, color="w"
                        if not np.isnan(grid[i, j]) and grid[i, j] < np.nanmean(grid) else "k")
        ax.set_xticks(range(len(xs)), [shown(x_key, v) for v in xs])
        ax.set_yticks(range(len(ys)), [shown(y_key, v) for v in ys])
        ax.set_xlabel(x_key)
        ax.set_ylabel(y_key)
        extra = f" (other keys: {', '.join(keys[2:])})" if len(keys) > 2 else ""
        ax.set_title("Process window: H_max, and where the part tears or what stopped it" + extra,
                     fontsize=9)
    pc.save(fig, out, "sweep_limit.png", written)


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
    plot_limit(table, keys, out, written)
    plot_scalars(table, keys, out, written)
    return written


if __name__ == "__main__":
    pc.run_main(main)
