#!/usr/bin/env python3
"""The figures a user decides on, for several `hgmf run` folders of one part side by side
(for example the planar slice against the sphere sector, docs/round_bed.md):

- from summary.json: the forming height H at the stop and why it stopped, the thinnest wall
  and the initial radius of its material point, D_w/D0, the largest punch force, the
  median and largest force-balance error, the particle count, the bed's porosity, the
  wall time;
- from history.csv, at given strokes (linear interpolation between rows): the punch force,
  the beads' load on the sheet, the chamber wall's load (its friction: the Janssen loss)
  and the force-balance error;
- from pressure.csv: the bead pressure on the sheet p(r) at the saved stage nearest each
  asked forming height, as ring-weighted means over radial bands (sum p 2 pi r dr over the
  band's area), from the window-mean pressure (`pressure_mean_MPa`).

    python3 tools/compare_runs.py [--strokes 10,20,30] [--heights 20,30,40]
                                  [--bands 0,9,18,27,36,45] [--bulge DIR]
                                  LABEL=DIR [LABEL=DIR ...]

With `--bulge DIR` (an `hgmf bulge --set bulge.setup=tooling` folder of the same sheet) it
adds the fine-bed limit: each run's mean bead pressure over the chamber at its last
history row (the beads' load on the sheet over pi R^2 of the chamber, R from the run's
case.toml) against the uniform pressure that forms the same pole height (the bulge's
history interpolated at the run's H), the spread of the bead pressure over the chamber
at the last stage (its coefficient of variation, ring-weighted), and the difference of the
shapes z(r)/H inside the die opening (rms, both shapes from their lowest point).

It prints Markdown tables. Exit status 0, or 2 for bad input (a missing folder or file).
"""
import argparse
import json
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import hgmf_results as results  # noqa: E402


def numbers(text):
    return [float(x) for x in text.split(",") if x.strip()]


def interpolate_at(x, y, at):
    """y at x = at, linear between rows; nan outside the rows' range."""
    if len(x) == 0 or at < x.min() or at > x.max():
        return math.nan
    return float(np.interp(at, x, y))


def ring_band_means(r_mm, p_MPa, bands_mm):
    """Ring-weighted mean pressure per radial band: sum p 2 pi r dr / band area, with dr from
    the midpoints between neighbouring rows (the elements' spacing along the radius)."""
    order = np.argsort(r_mm)
    r, p = r_mm[order], p_MPa[order]
    edges = np.concatenate(([0.0], 0.5 * (r[1:] + r[:-1]), [r[-1] + 0.5 * (r[-1] - r[-2])]))
    dr = np.diff(edges)
    means = []
    for lo, hi in zip(bands_mm[:-1], bands_mm[1:]):
        inside = (r >= lo) & (r < hi)
        area = float(np.sum(r[inside] * dr[inside]))
        means.append(float(np.sum(p[inside] * r[inside] * dr[inside]) / area) if area > 0 else math.nan)
    return means


def stage_nearest(pressure, height_mm):
    """The saved stage whose forming height is nearest height_mm, and that height."""
    stages = np.unique(pressure["stage"])
    heights = np.array([pressure["forming_height_mm"][pressure["stage"] == s][0] for s in stages])
    k = int(np.argmin(abs(heights - height_mm)))
    return stages[k], float(heights[k])


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="LABEL=DIR, a result folder of hgmf run")
    parser.add_argument("--strokes", type=numbers, default=[10.0, 20.0, 30.0], help="mm")
    parser.add_argument("--heights", type=numbers, default=[20.0, 30.0, 40.0], help="mm")
    parser.add_argument("--bands", type=numbers, default=[0.0, 9.0, 18.0, 27.0, 36.0, 45.0],
                        help="radial band edges, mm")
    parser.add_argument("--bulge", help="an hgmf bulge folder (setup = tooling) to compare with")
    args = parser.parse_args()

    runs, sheets = [], []
    for item in args.runs:
        label, sep, folder = item.partition("=")
        if not sep:
            label, folder = pathlib.Path(item).name, item
        folder = pathlib.Path(folder)
        try:
            summary = json.loads((folder / "summary.json").read_text())
            history = results.read_table(folder / "history.csv")
            pressure = results.read_table(folder / "pressure.csv")
            sheet = results.read_table(folder / "sheet.csv") if args.bulge else None
        except (OSError, ValueError, results.ResultError) as error:
            print(f"compare_runs.py: {folder}: {error}", file=sys.stderr)
            return 2
        runs.append((label, summary, history, pressure))
        sheets.append((folder, sheet))

    print("| figure | " + " | ".join(label for label, *_ in runs) + " |")
    print("| --- |" + " --- |" * len(runs))
    rows = [
        ("bed", lambda s: s.get("bed_geometry", "slice")),
        ("particles", lambda s: s.get("particles")),
        ("bed porosity", lambda s: s.get("bed_porosity")),
        ("stop", lambda s: s.get("stop_reason")),
        ("H at the stop [mm]", lambda s: s.get("forming_height_mm")),
        ("stroke at the stop [mm]", lambda s: s.get("stroke_mm")),
        ("thinnest wall [mm]", lambda s: s.get("min_thickness_mm")),
        ("its initial radius [mm]", lambda s: s.get("min_thickness_initial_radius_mm")),
        ("D_w/D0", lambda s: s.get("flange_diameter_ratio")),
        ("largest FLC ratio (1: the forming limit)", lambda s: s.get("max_flc_ratio")),
        ("largest punch force [kN]", lambda s: s.get("punch_force_max_kN")),
        ("force-balance error, median", lambda s: s.get("median_force_balance_error")),
        ("force-balance error, largest", lambda s: s.get("max_force_balance_error")),
        ("wall time [s]", lambda s: s.get("wall_time_s")),
    ]
    for name, get in rows:
        print(f"| {name} | " + " | ".join(fmt(get(s)) for _, s, _, _ in runs) + " |")
    # The balance's error past the first 5 mm, where the bed is loaded throughout (the first
    # rows, with a punch force of a few kN, give errors near 1 that say little).
    past = [abs(h["balance_error"][h["stroke_mm"] > 5.0]) if "balance_error" in h else np.array([])
            for _, _, h, _ in runs]
    for name, q in (("median", 50), ("90th percentile", 90)):
        print(f"| force-balance error past 5 mm of stroke, {name} | "
              + " | ".join(fmt(float(np.percentile(e, q)) if e.size else math.nan) for e in past)
              + " |")
    per_stroke = [
        ("punch force", "punch_force_kN", "kN"),
        ("bead load on the sheet", "sheet_load_kN", "kN"),
        ("chamber wall's load (friction)", "chamber_reaction_kN", "kN"),
        ("force-balance error", "balance_error", ""),
    ]
    for name, column, unit in per_stroke:
        for stroke in args.strokes:
            values = [interpolate_at(h["stroke_mm"], h[column], stroke)
                      if column in h else math.nan for _, _, h, _ in runs]
            suffix = f" [{unit}]" if unit else ""
            print(f"| {name} at {fmt(stroke)} mm of stroke{suffix} | "
                  + " | ".join(fmt(v) for v in values) + " |")

    print()
    bands = args.bands
    band_names = [f"{fmt(lo)}-{fmt(hi)} mm" for lo, hi in zip(bands[:-1], bands[1:])]
    print("| run | stage | H [mm] | " + " | ".join(band_names) + " |")
    print("| --- | --- | --- |" + " --- |" * len(band_names))
    for height in args.heights:
        for label, _, _, pressure in runs:
            stage, at = stage_nearest(pressure, height)
            chosen = pressure["stage"] == stage
            means = ring_band_means(pressure["r_mm"][chosen], pressure["pressure_mean_MPa"][chosen],
                                    bands)
            print(f"| {label} | {int(stage)} | {fmt(at)} | " + " | ".join(fmt(m) for m in means) + " |")
    if args.bulge:
        return compare_with_bulge(pathlib.Path(args.bulge), runs, sheets)
    return 0


def lowest_point_profile(r_mm, z_mm, radii_mm):
    """z(r) - z(0) at the given radii, linear between nodes (nodes sorted by r)."""
    order = np.argsort(r_mm)
    r, z = r_mm[order], z_mm[order]
    return np.interp(radii_mm, r, z) - np.interp(0.0, r, z)


def compare_with_bulge(folder, runs, sheets):
    try:
        history = results.read_table(folder / "history.csv")
        final = results.read_table(folder / "sheet_final.csv")
    except (OSError, ValueError, results.ResultError) as error:
        print(f"compare_runs.py: {folder}: {error}", file=sys.stderr)
        return 2
    case = results.read_case(folder / "case.toml") or {}
    die_radius_mm = 0.5e3 * case.get("tools.die_opening_diameter", 0.080)
    radii = np.linspace(0.0, die_radius_mm, 41)[:-1] + 0.5 * die_radius_mm / 40
    bulge_height = float(np.max(abs(final["z_mm"] - final["z_mm"][np.argmin(final["r_mm"])])))
    bulge_shape = lowest_point_profile(final["r_mm"], final["z_mm"], radii) / bulge_height
    print()
    print(f"The fine-bed limit against `hgmf bulge` ({folder}): its pole height "
          f"{fmt(bulge_height)} mm at {fmt(float(history['pressure_MPa'][-1]))} MPa.")
    print()
    print("| run | particles | H [mm] | mean bead pressure [MPa] | uniform pressure at that H [MPa] "
          "| ratio | bead pressure spread (CV) | shape difference, rms of z/H |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (label, summary, history_run, pressure), (run_folder, sheet) in zip(runs, sheets):
        run_case = results.read_case(run_folder / "case.toml") or {}
        chamber_radius_mm = 0.5e3 * run_case.get("tools.chamber_diameter", 0.090)
        height = float(history_run["forming_height_mm"][-1])
        load_kN = float(history_run["sheet_load_kN"][-1])
        mean_MPa = load_kN * 1e3 / (math.pi * chamber_radius_mm**2)
        uniform_MPa = interpolate_at(history["pole_height_mm"], history["pressure_MPa"], height)
        last = pressure["stage"] == pressure["stage"].max()
        r, p = pressure["r_mm"][last], pressure["pressure_mean_MPa"][last]
        inside = r < chamber_radius_mm
        r, p = r[inside], p[inside]
        weight = r / r.sum()
        mean_p = float(np.sum(weight * p))
        spread = math.sqrt(max(0.0, float(np.sum(weight * (p - mean_p) ** 2)))) / mean_p
        stage = sheet["stage"] == sheet["stage"].max()
        shape = lowest_point_profile(sheet["r_mm"][stage], sheet["z_mm"][stage], radii)
        shape_height = float(np.max(abs(shape)))
        difference = math.sqrt(float(np.mean((shape / shape_height - bulge_shape) ** 2)))
        ratio = mean_MPa / uniform_MPa if uniform_MPa == uniform_MPa else math.nan
        print(f"| {label} | {summary.get('particles')} | {fmt(height)} | {fmt(mean_MPa)} | "
              f"{fmt(uniform_MPa)} | {fmt(ratio)} | {fmt(spread)} | {fmt(difference, 2)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
