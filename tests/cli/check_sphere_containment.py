#!/usr/bin/env python3
"""Every sphere of a sector run stays in the chamber: at each forming stage its centre lies
outside the frictionless core (rho > r_core = 2 d_max / Theta, read from the run's case.toml)
and above the sheet's mid-surface (sheet.csv of the same stage, interpolated in r).  A wall
that let a centre through (docs/dem.md, "One-sided walls") leaves a sphere inside the core or
under the sheet.

    python3 check_sphere_containment.py RESULT_DIR
"""
import csv
import math
import pathlib
import sys
import tomllib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "plots"))
from check_vtk import DTYPES, decode, split_appended  # noqa: E402

folder = pathlib.Path(sys.argv[1])


def number(text):
    """The number of a case value written with its unit ("0.00014 m")."""
    return float(str(text).split()[0])


with open(folder / "case.toml", "rb") as stream:
    case = tomllib.load(stream)
bed = case["bed"]
d_max = max(number(d) for d in bed["particle_diameters"]) * float(bed["size_amplification"])
core_m = 2.0 * d_max / number(bed["sector_angle"]) if bed["sector_axis"] == "core" else 0.0


def spheres(path):
    """Centres (n x 3) and radii of the sector's own spheres (copy 0) of a stage file."""
    root, blob = split_appended(path.read_bytes())
    header = DTYPES[root.get("header_type", "UInt32")]
    compressed = root.get("compressor") is not None
    arrays = {a.get("Name"): decode(a, blob, header, [], compressed) for a in root.iter("DataArray")}
    own = arrays["copy"] == 0
    return arrays["Points"][own], arrays["radius_m"][own]


with open(folder / "sheet.csv", newline="") as stream:
    sheet = list(csv.DictReader(stream))
problems = []
stages = sorted({int(row["stage"]) for row in sheet})
for stage in stages:
    path = folder / "spheres" / f"stage_{stage}.vtp"
    if not path.is_file():
        problems.append(f"no {path.name}")
        continue
    rows = sorted((float(r["r_mm"]), float(r["z_mm"])) for r in sheet if int(r["stage"]) == stage)
    r_mm = np.array([r for r, _ in rows])
    z_mm = np.array([z for _, z in rows])
    centres, radii = spheres(path)
    rho_mm = np.hypot(centres[:, 0], centres[:, 2]) * 1e3
    y_mm = centres[:, 1] * 1e3
    inside_core = np.count_nonzero(rho_mm < core_m * 1e3)
    under_sheet = np.count_nonzero(y_mm < np.interp(rho_mm, r_mm, z_mm))
    print(f"stage {stage}: {len(radii)} spheres, {inside_core} inside the core "
          f"(r_core = {core_m * 1e3:.3f} mm, nearest centre {rho_mm.min():.3f} mm), "
          f"{under_sheet} under the sheet's mid-surface (lowest centre {y_mm.min():.3f} mm)")
    if inside_core:
        problems.append(f"stage {stage}: {inside_core} sphere centres inside the core")
    if under_sheet:
        problems.append(f"stage {stage}: {under_sheet} sphere centres under the sheet")
if not stages:
    problems.append("sheet.csv has no stage")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print("spheres contained")
