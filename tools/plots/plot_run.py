#!/usr/bin/env python3
"""Plots of one `hgmf run`: forming limit diagram with the strain loci, thickness, forming
height and punch force, bead pressure, part contour and force chains.

    python3 tools/plots/plot_run.py RESULT_DIR [--out DIR] [--temperature DEGC]

Reads from RESULT_DIR (docs/outputs.md): history.csv, sheet.csv, pressure.csv, summary.json,
case.toml (the process temperature, and the die outline drawn on the contour),
and when present fld.csv (the FLC; the curve at the process temperature of case.toml or
--temperature is drawn) and contacts_stage<N>.csv (x1_mm,y1_mm,x2_mm,y2_mm,force_N_per_m).
Writes PNGs into --out (default RESULT_DIR): fld_strains.png, fld_strains_stages.png,
thickness.png, thinning.png, history.png, flange.png (wrinkling in the holder clearance),
pressure.png, contour.png, force_chains_stage<N>.png.  A figure
whose input is missing is skipped with a note; a malformed input is an error (status 2).
"""
import argparse
import math
import multiprocessing
import os
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import plot_common as pc  # noqa: E402
from plot_common import results  # noqa: E402  (tools/hgmf_results.py)
from plot_common import np, plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

SHEET_COLUMNS = ("stage", "forming_height_mm", "initial_radius_mm", "r_mm", "z_mm", "arc_mm",
                 "thickness_mm", "major_strain", "minor_strain")
HISTORY_COLUMNS = ("stroke_mm", "forming_height_mm", "punch_force_kN")
PRESSURE_COLUMNS = ("stage", "forming_height_mm", "r_mm", "pressure_MPa")
FLD_COLUMNS = ("temperature_C", "minor_strain", "major_strain")
CONTACT_COLUMNS = ("x1_mm", "y1_mm", "x2_mm", "y2_mm", "force_N_per_m")


def read_case(result_dir: pathlib.Path):
    """The run's resolved case.toml as {"section.key": SI value} (hgmf_results.read_case), or
    None (missing or unreadable: the figures that need it lose only the die outline or the
    default FLC temperature)."""
    return results.read_case(result_dir / "case.toml")


def case_number(case, key):
    """A numeric case value in SI (m, rad, degC), or None."""
    value = (case or {}).get(key)
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) \
        else None


def case_mm(case, key):
    """A length of the case in mm, or None."""
    value = case_number(case, key)
    return None if value is None else value * 1e3


def die_profile_mm(case):
    """(r, z) of the die surface in mm (the conical part): the flat face at z = 0, the entrance fillet
    R_D tangent to it and to the cone wall, which meets it at r = d0/2 and narrows at the
    half-cone angle down to the cone depth.  None without the tool keys."""
    d0 = case_mm(case, "tools.die_opening_diameter")
    fillet = case_mm(case, "tools.die_fillet_radius")
    angle = case_number(case, "tools.cone_half_angle")
    depth = case_mm(case, "tools.cone_depth")
    blank = case_mm(case, "sheet.blank_diameter")
    if None in (d0, fillet, angle, depth):
        return None
    centre_r, centre_z = d0 / 2 + fillet * math.cos(angle), -fillet
    # The fillet from the cone tangent point (at angle pi - alpha seen from the centre) up to
    # the face tangent point (straight above the centre).
    arc = np.linspace(math.pi - angle, 0.5 * math.pi, 20)
    fillet_r, fillet_z = centre_r + fillet * np.cos(arc), centre_z + fillet * np.sin(arc)
    tangent_z = -fillet * (1 - math.sin(angle))
    bottom_r = d0 / 2 - (depth + tangent_z) * math.tan(angle)
    outer = max(centre_r, (blank or d0 * 1.6) / 2 + 5.0)
    r = np.concatenate([[bottom_r], fillet_r, [outer]])
    z = np.concatenate([[-depth], fillet_z, [0.0]])
    return r, z


def process_temperature(result_dir: pathlib.Path):
    """process.temperature from the run's resolved case.toml, in degC."""
    return case_number(read_case(result_dir), "process.temperature")


def flc_at(fld, temperature):
    """The FLC (minor, major) at the tabulated temperature closest to `temperature`."""
    temperatures = np.unique(fld["temperature_C"])
    chosen = temperatures[0] if temperature is None else \
        temperatures[np.argmin(np.abs(temperatures - temperature))]
    rows = fld["temperature_C"] == chosen
    order = np.argsort(fld["minor_strain"][rows])
    return chosen, fld["minor_strain"][rows][order], fld["major_strain"][rows][order]


def stages_of(sheet):
    stages = np.unique(sheet["stage"])
    heights = [float(sheet["forming_height_mm"][sheet["stage"] == s][0]) for s in stages]
    return stages, np.array(heights)


def fracture_point(sheet, summary):
    """(minor, major) of the element that fractured, at the stage nearest the fracture height."""
    fracture = (summary or {}).get("fracture") or {}
    if not pc.is_true(fracture.get("predicted", False)):
        return None
    stages, heights = stages_of(sheet)
    height = fracture.get("forming_height_mm")
    stage = stages[-1] if height is None else stages[np.argmin(np.abs(heights - height))]
    rows = np.flatnonzero(sheet["stage"] == stage)
    radius = fracture.get("initial_radius_mm")
    if radius is None:
        index = rows[np.argmax(sheet["major_strain"][rows])]
    else:
        index = rows[np.argmin(np.abs(sheet["initial_radius_mm"][rows] - radius))]
    return sheet["minor_strain"][index], sheet["major_strain"][index], fracture


def draw_flc(ax, flc, margin=None):
    """The FLC and, with `margin`, the safety band between it and (1 - margin) times it.  The
    curve is drawn over every path ratio of fld.csv (-1 to 1); the axes are the caller's (the
    limit grows without bound towards path ratio -1 and would flatten the part's strains)."""
    if flc is None:
        return
    temperature, minor, major = flc
    ax.plot(minor, major, "k-", lw=2.0, label=f"FLC at {temperature:g} °C", scalex=False,
            scaley=False, zorder=3)
    if margin:
        ax.fill_between(minor, (1.0 - margin) * major, major, color="orange", alpha=0.3, lw=0,
                        label=f"safety margin {100 * margin:g} % under the FLC", zorder=0)
        ax.plot(minor, (1.0 - margin) * major, color="darkorange", lw=1.0, ls="--",
                scalex=False, scaley=False, zorder=3)


def frame_fld(ax, minor, major, flc):
    """Axes over the part's whole strain range, with the FLC inside that minor-strain range."""
    low, high = float(np.min(minor)), float(np.max(minor))
    span = max(high - low, 0.05)
    low, high = low - 0.15 * span, high + 0.15 * span
    top = float(np.max(major))
    if flc is not None:
        _, flc_minor, flc_major = flc
        inside = (flc_minor >= low) & (flc_minor <= high)
        if np.any(inside):
            top = max(top, float(np.max(flc_major[inside])))
    ax.set_xlim(low, high)
    ax.set_ylim(min(0.0, float(np.min(major))), 1.1 * top if top > 0 else 1.0)


def worst_element(sheet):
    """Row index of the element closest to the FLC (largest flc_ratio) over every stage."""
    if not isinstance(sheet.get("flc_ratio"), np.ndarray) or not sheet["flc_ratio"].size:
        return None
    ratio = np.nan_to_num(sheet["flc_ratio"], nan=-np.inf)
    return int(np.argmax(ratio))


def stop_text(summary):
    """Why the run ended, from summary.json (stop_reason, limited_by), or ''."""
    summary = summary or {}
    reason = summary.get("stop_reason") or summary.get("limited_by")
    return f"run stopped: {str(reason).replace('_', ' ')}" if reason else ""


def fld_axes(ax):
    ax.set_xlabel("minor true strain ε₂")
    ax.set_ylabel("major true strain ε₁")
    ax.axvline(0.0, color="0.5", lw=0.8)


def plot_fld(sheet, flc, summary, out, written, margin=0.1):
    stages, heights = stages_of(sheet)
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    for stage in stages[:-1]:
        rows = sheet["stage"] == stage
        ax.scatter(sheet["minor_strain"][rows], sheet["major_strain"][rows], s=6, color="0.75",
                   zorder=1)
    if len(stages) > 1:
        ax.scatter([], [], s=6, color="0.75", label="earlier stages")
    last = sheet["stage"] == stages[-1]
    points = ax.scatter(sheet["minor_strain"][last], sheet["major_strain"][last], s=14,
                        c=sheet["initial_radius_mm"][last], cmap="viridis", zorder=2,
                        label=f"last stage, H = {heights[-1]:.3g} mm")
    fig.colorbar(points, ax=ax).set_label("initial radius (mm)")
    draw_flc(ax, flc, margin)
    worst = worst_element(sheet)
    if worst is not None:
        ax.scatter([sheet["minor_strain"][worst]], [sheet["major_strain"][worst]], marker="o",
                   s=140, facecolor="none", edgecolor="blue", lw=2.0, zorder=4,
                   label=f"closest to the FLC: ratio {sheet['flc_ratio'][worst]:.3g} "
                         f"(r0 = {sheet['initial_radius_mm'][worst]:.3g} mm, "
                         f"stage {int(sheet['stage'][worst])})")
    marked = fracture_point(sheet, summary)
    if marked is not None:
        minor, major, fracture = marked
        ax.scatter([minor], [major], marker="X", s=160, color="red", edgecolor="k", zorder=5,
                   label=f"predicted fracture: {fracture.get('zone', '?')}, "
                         f"H = {fracture.get('forming_height_mm', float('nan')):.3g} mm")
    frame_fld(ax, sheet["minor_strain"], sheet["major_strain"], flc)
    fld_axes(ax)
    stop = stop_text(summary)
    ax.set_title("Forming limit diagram: principal strains of every element"
                 + (f"\n{stop}" if stop else ""))
    ax.legend(loc="upper left")
    pc.save(fig, out, "fld_strains.png", written)


def plot_fld_stages(sheet, flc, out, written, max_panels=12, margin=0.1):
    stages, heights = stages_of(sheet)
    chosen = np.unique(np.linspace(0, len(stages) - 1, min(max_panels, len(stages))).round().astype(int))
    n = len(chosen)
    columns = min(4, n)
    rows = math.ceil(n / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns + 1.0, 2.9 * rows + 0.6),
                             sharex=True, sharey=True, squeeze=False)
    low, high = np.min(sheet["initial_radius_mm"]), np.max(sheet["initial_radius_mm"])
    for ax, index in zip(axes.flat, chosen):
        selected = sheet["stage"] == stages[index]
        points = ax.scatter(sheet["minor_strain"][selected], sheet["major_strain"][selected], s=6,
                            c=sheet["initial_radius_mm"][selected], cmap="viridis", vmin=low,
                            vmax=high)
        draw_flc(ax, flc, margin)
        ax.set_title(f"stage {int(stages[index])}, H = {heights[index]:.3g} mm", fontsize=9)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    frame_fld(axes.flat[0], sheet["minor_strain"], sheet["major_strain"], flc)
    for ax in axes[-1]:
        ax.set_xlabel("minor strain ε₂")
    for ax in axes[:, 0]:
        ax.set_ylabel("major strain ε₁")
    fig.colorbar(points, ax=axes, shrink=0.8).set_label("initial radius (mm)")
    fig.suptitle("Strain loci per saved stage")
    pc.save(fig, out, "fld_strains_stages.png", written)


def plot_thickness(sheet, summary, out, written):
    stages, heights = stages_of(sheet)
    colours = pc.stage_colours(len(stages))
    fig, (left, right) = plt.subplots(1, 2, figsize=(12.0, 4.8), sharey=True)
    for stage, colour in zip(stages, colours):
        rows = sheet["stage"] == stage
        order = np.argsort(sheet["initial_radius_mm"][rows])
        left.plot(sheet["initial_radius_mm"][rows][order], sheet["thickness_mm"][rows][order],
                  color=colour, lw=1.3)
        order = np.argsort(sheet["arc_mm"][rows])
        right.plot(sheet["arc_mm"][rows][order], sheet["thickness_mm"][rows][order], color=colour,
                   lw=1.3)
    if summary and summary.get("min_thickness_mm") is not None:
        left.scatter([summary.get("min_thickness_initial_radius_mm", np.nan)],
                     [summary["min_thickness_mm"]], marker="v", s=70, color="red", zorder=3,
                     label=f"thinnest: {summary['min_thickness_mm']:.3g} mm")
        left.legend(loc="lower left")
    left.set_xlabel("initial radius (mm)")
    right.set_xlabel("current arc length along the generatrix from the pole (mm)")
    left.set_ylabel("thickness (mm)")
    left.set_title("Thickness against initial radius")
    right.set_title("Thickness against current arc length")
    pc.stage_colorbar(fig, [left, right], heights, "forming height H (mm)")
    pc.save(fig, out, "thickness.png", written)


def plot_thinning(sheet, summary, out, written):
    """Thinning in percent of t0 against the initial radius per stage (negative: thickened)."""
    if "thinning_percent" not in sheet or not isinstance(sheet["thinning_percent"], np.ndarray):
        return
    stages, heights = stages_of(sheet)
    colours = pc.stage_colours(len(stages))
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    for stage, colour in zip(stages, colours):
        rows = sheet["stage"] == stage
        order = np.argsort(sheet["initial_radius_mm"][rows])
        ax.plot(sheet["initial_radius_mm"][rows][order], sheet["thinning_percent"][rows][order],
                color=colour, lw=1.3)
    ax.axhline(0.0, color="0.4", lw=0.8, ls=":")
    if summary and summary.get("thinning_max_percent") is not None:
        ax.scatter([summary.get("min_thickness_initial_radius_mm", np.nan)],
                   [summary["thinning_max_percent"]], marker="v", s=70, color="red", zorder=3,
                   label=f"largest thinning: {summary['thinning_max_percent']:.3g} %")
        ax.legend(loc="best")
    ax.set_xlabel("initial radius (mm)")
    ax.set_ylabel("thinning (% of t0; < 0: thickened)")
    ax.set_title("Thinning against initial radius")
    pc.stage_colorbar(fig, ax, heights, "forming height H (mm)")
    pc.save(fig, out, "thinning.png", written)


def plot_flange(sheet, history, summary, out, written):
    """The flange in the holder clearance: wrinkle height per stage, and the wrinkling load
    ratio and the restraint of the waves against stroke (docs/wrinkling.md)."""
    has_sheet = sheet is not None and isinstance(sheet.get("wrinkle_height_mm"), np.ndarray)
    has_history = history is not None and isinstance(history.get("wrinkling_load_ratio"),
                                                     np.ndarray)
    if not has_sheet and not has_history:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(12.0, 4.6))
    if has_sheet:
        stages, heights = stages_of(sheet)
        colours = pc.stage_colours(len(stages))
        for stage, colour in zip(stages, colours):
            rows = (sheet["stage"] == stage) & (sheet["wrinkle_height_mm"] > 0.0)
            if not np.any(rows):
                continue
            order = np.argsort(sheet["r_mm"][rows])
            left.plot(sheet["r_mm"][rows][order], sheet["wrinkle_height_mm"][rows][order],
                      color=colour, lw=1.3)
        pc.stage_colorbar(fig, left, heights, "forming height H (mm)")
    left.set_xlabel("current radius r (mm)")
    left.set_ylabel("peak-to-peak wrinkle height (mm)")
    left.set_title("Wrinkles in the holder clearance (at most the clearance)")
    if has_history:
        stroke = history["stroke_mm"]
        right.semilogy(stroke, np.maximum(history["wrinkling_load_ratio"], 1e-6), "C0-", lw=1.5,
                       label="wrinkling load ratio (>= 1: wrinkles)")
        right.axhline(1.0, color="C0", ls=":", lw=1.0)
        right.set_ylabel("wrinkling load ratio")
        right.set_xlabel("punch stroke (mm)")
        twin = right.twinx()
        restraint = history.get("wrinkle_restraint_bending_kN", 0.0) + history.get(
            "wrinkle_restraint_friction_kN", 0.0)
        if isinstance(restraint, np.ndarray):
            twin.plot(stroke, restraint, "C3-", lw=1.3, label="restraint of the waves (kN)")
            twin.set_ylabel("restraint of the waves, ring force (kN)")
        lines = right.get_legend_handles_labels()
        more = twin.get_legend_handles_labels()
        right.legend(lines[0] + more[0], lines[1] + more[1], loc="best")
        wrinkling = (summary or {}).get("wrinkling") or {}
        onset = wrinkling.get("onset_forming_height_mm")
        title = "Flange wrinkling"
        if onset is not None:
            title += f": onset at H = {onset:.3g} mm"
        right.set_title(title)
    pc.save(fig, out, "flange.png", written)


def plot_history(history, summary, out, written):
    has_flange = "flange_diameter_ratio" in history and isinstance(history["flange_diameter_ratio"], np.ndarray)
    n = 3 if has_flange else 2
    fig, axes = plt.subplots(n, 1, figsize=(7.5, 2.6 * n + 0.5), sharex=True)
    stroke = history["stroke_mm"]
    axes[0].plot(stroke, history["forming_height_mm"], "C0-", lw=1.6, label="forming height")
    axes[1].plot(stroke, history["punch_force_kN"], "C3-", lw=1.6, label="punch force")
    fracture = (summary or {}).get("fracture") or {}
    if pc.is_true(fracture.get("predicted", False)) and fracture.get("forming_height_mm") is not None:
        axes[0].axhline(fracture["forming_height_mm"], color="red", ls="--", lw=1.0,
                        label=f"predicted fracture at H = {fracture['forming_height_mm']:.3g} mm")
    axes[0].set_ylabel("forming height H (mm)")
    axes[1].set_ylabel("punch force (kN)")
    if has_flange:
        axes[2].plot(stroke, history["flange_diameter_ratio"], "C2-", lw=1.6, label="D_w / D0")
        axes[2].set_ylabel("flange diameter ratio D_w/D0")
    for ax in axes:
        ax.legend(loc="best")
    axes[-1].set_xlabel("punch stroke (mm)")
    axes[0].set_title("Forming height, punch force and flange draw-in against stroke")
    pc.save(fig, out, "history.png", written)


def plot_pressure(pressure, out, written):
    """The bead pressure per stage against the current radius and against the arc length,
    the window mean of pressure.csv (pressure_mean_MPa) as lines and the raw pressure of each
    element's segment as faint dots behind (one bead on a segment or none: the raw value
    jumps between zero and several times the mean)."""
    stages = np.unique(pressure["stage"])
    heights = np.array([pressure["forming_height_mm"][pressure["stage"] == s][0] for s in stages])
    has_mean = isinstance(pressure.get("pressure_mean_MPa"), np.ndarray)
    has_arc = isinstance(pressure.get("arc_mm"), np.ndarray)
    mean = pressure["pressure_mean_MPa"] if has_mean else pressure["pressure_MPa"]
    low, high = float(np.min(heights)), float(np.max(heights))
    norm = plt.Normalize(low, high if high > low else low + 1.0)
    cmap = plt.get_cmap("plasma")
    axes_count = 2 if has_arc else 1
    fig, axes = plt.subplots(1, axes_count, figsize=(6.2 * axes_count + 1.2, 4.8), sharey=True,
                             squeeze=False)
    axes = axes[0]
    abscissae = [("r_mm", "current radius r (mm)")]
    if has_arc:
        abscissae.append(("arc_mm", "arc length along the generatrix from the pole (mm)"))
    for ax, (column, label) in zip(axes, abscissae):
        for stage, height in zip(stages, heights):
            rows = pressure["stage"] == stage
            order = np.argsort(pressure[column][rows])
            colour = cmap(norm(height))
            ax.scatter(pressure[column][rows], pressure["pressure_MPa"][rows], s=5, color=colour,
                       alpha=0.35, linewidths=0, zorder=1)
            ax.plot(pressure[column][rows][order], mean[rows][order], color=colour, lw=1.6,
                    zorder=2)
        ax.set_xlabel(label)
    axes[0].set_ylabel("bead pressure on the sheet (MPa)")
    # The axis follows the means: the raw spikes (a bead on one segment) would flatten them.
    top = float(np.nanmax(mean)) if mean.size else 1.0
    axes[0].set_ylim(bottom=0.0, top=1.5 * top if top > 0 else 1.0)
    window = pressure.get("pressure_window_mm")
    if has_mean and isinstance(window, np.ndarray) and window.size:
        what = f"lines: mean over a {float(window[0]):.3g} mm window; dots: raw per segment"
    else:
        what = "raw per segment (no window mean in pressure.csv)"
    fig.suptitle(f"Bead pressure on the sheet per stage ({what})", fontsize=11)
    mappable = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(mappable, ax=list(axes)).set_label("forming height H (mm)")
    pc.save(fig, out, "pressure.png", written)


def plot_contour(sheet, case, out, written):
    stages, heights = stages_of(sheet)
    colours = pc.stage_colours(len(stages))
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    die = die_profile_mm(case)
    if die is not None:
        ax.plot(*die, color="0.35", lw=2.2, label="die surface (case.toml)")
        ax.legend(loc="lower right")
    for stage, colour in zip(stages, colours):
        rows = sheet["stage"] == stage
        order = np.argsort(sheet["initial_radius_mm"][rows])
        ax.plot(sheet["r_mm"][rows][order], sheet["z_mm"][rows][order], color=colour, lw=1.4)
    ax.set_aspect("equal", adjustable="datalim")
    ax.axhline(0.0, color="0.4", lw=0.8, ls=":")
    ax.set_xlabel("radius r (mm)")
    ax.set_ylabel("height z (mm), die face at 0")
    ax.set_title("Generatrix contour of the part per stage (mid-surface)")
    pc.stage_colorbar(fig, ax, heights, "forming height H (mm)")
    pc.save(fig, out, "contour.png", written)


def stage_positions(tables):
    """{stage: (stroke_mm, forming_height_mm)} from the tables that carry them (sheet.csv,
    pressure.csv); a stage missing from both is absent."""
    positions = {}
    for table in tables:
        if table is None or not isinstance(table.get("stroke_mm"), np.ndarray):
            continue
        for stage in np.unique(table["stage"]):
            rows = table["stage"] == stage
            positions.setdefault(int(stage), (float(table["stroke_mm"][rows][0]),
                                              float(table["forming_height_mm"][rows][0])))
    return positions


def read_contacts(path):
    """A contacts_stage<N>.csv with only the contacts above the stage's mean normal force
    (the strong network that carries the load; the weak ones below it hide the chains),
    strongest last."""
    contacts = pc.read_table(path, CONTACT_COLUMNS)
    force = np.abs(contacts["force_N_per_m"])
    mean = float(force.mean()) if force.size else 0.0
    strong = np.flatnonzero(force > mean)
    strong = strong[np.argsort(force[strong])]
    kept = {name: contacts[name][strong] for name in CONTACT_COLUMNS}
    kept["force_N_per_m"] = np.abs(kept["force_N_per_m"])
    return kept, mean, force.size


def common_force_scale(contact_sets):
    """The top of the one colour scale of every stage's force chains: the largest contact
    force of all stages (1 when there is none)."""
    peak = max((float(c["force_N_per_m"].max()) for c in contact_sets if c["force_N_per_m"].size),
               default=0.0)
    return peak if peak > 0 else 1.0


CONTACT_STAGE_FILE = re.compile(r"contacts_stage(\d+)\.csv")


def _stage_of(path):
    """N of a contacts_stage<N>.csv."""
    return int(CONTACT_STAGE_FILE.fullmatch(path.name).group(1))


def _read_stage_contacts(path):
    return (_stage_of(path),) + read_contacts(path)


def _force_chain_figure(job):
    """One stage's force-chain figure (a job of plot_force_chains); returns its path."""
    stage, contacts, mean, total, peak, where, out = job
    norm = plt.Normalize(0.0, peak)
    force = contacts["force_N_per_m"]
    segments = np.stack([np.column_stack([contacts["x1_mm"], contacts["y1_mm"]]),
                         np.column_stack([contacts["x2_mm"], contacts["y2_mm"]])], axis=1)
    fig, ax = plt.subplots(figsize=(7.0, 7.0))
    lines = LineCollection(segments, linewidths=0.3 + 2.5 * force / peak, cmap="inferno_r",
                           norm=norm)
    lines.set_array(force)
    ax.add_collection(lines)
    ax.autoscale()
    ax.set_aspect("equal")
    ax.grid(False)
    fig.colorbar(lines, ax=ax, shrink=0.8).set_label(
        "normal force (N/m), also line width: one scale for all stages")
    ax.set_xlabel("r (mm), the slice's horizontal axis (x < 0: the mirror side)")
    ax.set_ylabel("z (mm), die face at 0")
    at = f", stroke {where[0]:.3g} mm, H = {where[1]:.3g} mm" if where else ""
    if stage == 0 and not where:
        at = ": the settled bed before the stroke"
    ax.set_title(f"Force chains, stage {stage}{at}\n{force.size} of {total} contacts: those "
                 f"above the mean force {mean:.3g} N/m", fontsize=10)
    return pc.save(fig, out, f"force_chains_stage{stage}.png", [])


def _in_parallel(function, jobs):
    """function over jobs, in order, on the cores this process may use (forked workers: the
    figures are the same files as drawn one after the other; a run's stage files are read
    and drawn at once on both cores of a 2-core machine, which halves the time of the
    plots' largest part)."""
    jobs = list(jobs)
    workers = min(len(jobs), len(os.sched_getaffinity(0)))
    if workers < 2:
        return [function(job) for job in jobs]
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        return pool.map(function, jobs, chunksize=1)


def plot_force_chains(paths, positions, out, written):
    """One figure per stage, every stage on the same colour (and width) scale: the largest
    contact force of all stages."""
    stages = _in_parallel(_read_stage_contacts, paths)
    if not stages:
        return
    peak = common_force_scale([contacts for _, contacts, _, _ in stages])
    jobs = [(stage, contacts, mean, total, peak, positions.get(stage), out)
            for stage, contacts, mean, total in stages]
    written.extend(_in_parallel(_force_chain_figure, jobs))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("result_dir", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, help="output folder (default: RESULT_DIR)")
    parser.add_argument("--temperature", type=float, help="FLC temperature in degC "
                        "(default: process.temperature of case.toml)")
    args = parser.parse_args()
    result_dir = args.result_dir
    if not result_dir.is_dir():
        raise pc.PlotInputError(f"{result_dir}: is not a folder")
    out = args.out or result_dir
    written = []
    summary = pc.read_json(result_dir / "summary.json")

    flc = None
    if (result_dir / "fld.csv").is_file():
        temperature = args.temperature if args.temperature is not None else process_temperature(result_dir)
        flc = flc_at(pc.read_table(result_dir / "fld.csv", FLD_COLUMNS), temperature)
        print(f"plot_run: FLC at {flc[0]:g} degC (process temperature "
              f"{'unknown' if temperature is None else f'{temperature:g} degC'})")

    sheet = None
    history = None
    case = read_case(result_dir)
    if (result_dir / "sheet.csv").is_file():
        sheet = pc.read_table(result_dir / "sheet.csv", SHEET_COLUMNS)
        if pc.n_rows(sheet) == 0:
            raise pc.PlotInputError(f"{result_dir / 'sheet.csv'}: no rows")
        margin = case_number(case, "output.flc_safety_margin")
        margin = 0.1 if margin is None else margin
        plot_fld(sheet, flc, summary, out, written, margin)
        plot_fld_stages(sheet, flc, out, written, margin=margin)
        plot_thickness(sheet, summary, out, written)
        plot_thinning(sheet, summary, out, written)
        plot_contour(sheet, case, out, written)
    else:
        print(f"plot_run: no sheet.csv in {result_dir}; FLD, thickness and contour skipped")
    if (result_dir / "history.csv").is_file():
        history = pc.read_table(result_dir / "history.csv", HISTORY_COLUMNS)
        plot_history(history, summary, out, written)
    else:
        print(f"plot_run: no history.csv in {result_dir}; history skipped")
    plot_flange(sheet, history, summary, out, written)
    pressure = None
    if (result_dir / "pressure.csv").is_file():
        pressure = pc.read_table(result_dir / "pressure.csv", PRESSURE_COLUMNS)
        if pc.n_rows(pressure):
            plot_pressure(pressure, out, written)
    contact_files = sorted((path for path in result_dir.glob("contacts_stage*.csv")
                            if CONTACT_STAGE_FILE.fullmatch(path.name)), key=_stage_of)
    plot_force_chains(contact_files, stage_positions([sheet, pressure]), out, written)
    return written


if __name__ == "__main__":
    pc.run_main(main)
