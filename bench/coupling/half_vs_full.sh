#!/usr/bin/env bash
# The check of spec section 5: the full section (wall to wall) against the half section
# (axis to wall, symmetry wall on the axis) on the small coupled case of the CLI tests
# (tests/cli/CMakeLists.txt, small_run), each with several bed seeds, so that the half-full
# difference can be judged against the seed-to-seed scatter of the half section.  Prints,
# per run, the summary figures, the punch force and the forming height at common strokes,
# and the bead pressure on the sheet (its ring-weighted mean over the chamber and a
# 5-band radial profile) at the last common stage; then the means and scatters.
# Usage: bench/coupling/half_vs_full.sh [BUILD_DIR] [N_SEEDS] [--set KEY=VALUE ...]
set -euo pipefail
build_dir=$(realpath "${1:-build}")
n_seeds=${2:-3}
shift $(($# < 2 ? $# : 2))
cd "$(dirname "$0")/../.."
out=results/half_vs_full
small_run=(--set "bed.height=20 mm" --set bed.size_amplification=5 --set sheet.elements=50
  --set sheet.thickness_points=5 --set "process.target_forming_height=2 mm")
for slice in half full; do
  for seed in $(seq 1 "$n_seeds"); do
    "$build_dir"/hgmf run "${small_run[@]}" --set "coupling.stage_interval=0.5 mm" \
      --set bed.slice=$slice --set bed.seed=$seed "$@" --threads 1 --quiet \
      --out "$out/${slice}_seed$seed" --force >/dev/null
  done
done
/usr/bin/python3 - "$out" "$n_seeds" <<'PY'
import csv, json, math, statistics, sys
from pathlib import Path
out, n_seeds = Path(sys.argv[1]), int(sys.argv[2])
chamber_mm = 45.0
strokes = (1.5, 2.0, 2.5)
bands = [(9.0 * k, 9.0 * (k + 1)) for k in range(5)]

def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))

def at_stroke(history, stroke, column):
    best = min(history, key=lambda r: abs(float(r["stroke_mm"]) - stroke))
    return float(best[column])

runs = {}
for slice_ in ("half", "full"):
    for seed in range(1, n_seeds + 1):
        d = out / f"{slice_}_seed{seed}"
        s = json.load(open(d / "summary.json"))
        h = rows(d / "history.csv")
        p = rows(d / "pressure.csv")
        runs[(slice_, seed)] = (s, h, p)
# The last stage every run reached (stages every 0.5 mm of stroke).
stage = min(max(int(r["stage"]) for r in p) for (_, _, p) in runs.values())
stage = min(stage, 5)  # 2.5 mm of stroke

def pressure_figures(p):
    pts = [(float(r["r_mm"]), float(r["pressure_MPa"])) for r in p if int(r["stage"]) == stage]
    dr = pts[1][0] - pts[0][0]
    # The axial force over the chamber's disc, as a pressure: sum p 2 pi r dr / (pi R^2).
    mean = sum(pr * 2 * math.pi * r * dr for r, pr in pts) / (math.pi * chamber_mm ** 2)
    profile = []
    for lo, hi in bands:
        inside = [(r, pr) for r, pr in pts if lo <= r < hi]
        profile.append(sum(pr * r for r, pr in inside) / sum(r for r, _ in inside))
    return mean, profile

table = {}
print(f"stage {stage}: pressures at stroke {0.5 * stage:.1f} mm")
print("run          particles  H_mm(stop) stroke_mm F_max_kN  "
      + "  ".join(f"F@{s}mm_kN H@{s}mm" for s in strokes)
      + "  p_mean_MPa  p_bands_MPa(0-9,9-18,18-27,27-36,36-45 mm)")
for (slice_, seed), (s, h, p) in runs.items():
    mean, profile = pressure_figures(p)
    forces = [at_stroke(h, st, "punch_force_kN") for st in strokes]
    heights = [at_stroke(h, st, "forming_height_mm") for st in strokes]
    table[(slice_, seed)] = dict(H=s["forming_height_mm"], F=s["punch_force_max_kN"],
                                 forces=forces, heights=heights, p=mean, bands=profile)
    print(f"{slice_:4s} seed {seed}  {s['particles']:9d}  {s['forming_height_mm']:9.3f} "
          f"{s['stroke_mm']:9.3f} {s['punch_force_max_kN']:8.2f}  "
          + "  ".join(f"{f:10.2f} {hh:6.3f}" for f, hh in zip(forces, heights))
          + f"  {mean:10.3f}  " + " ".join(f"{b:6.3f}" for b in profile))

def summary(slice_, key, index=None):
    vals = [table[(slice_, k)][key] if index is None else table[(slice_, k)][key][index]
            for k in range(1, n_seeds + 1)]
    return statistics.mean(vals), (statistics.stdev(vals) if len(vals) > 1 else 0.0)

print("\nmeans over seeds (standard deviation between seeds), full - half")
items = [("H at stop [mm]", "H", None), ("F max [kN]", "F", None)]
items += [(f"F at {st} mm [kN]", "forces", i) for i, st in enumerate(strokes)]
items += [(f"H at {st} mm [mm]", "heights", i) for i, st in enumerate(strokes)]
items += [("p mean [MPa]", "p", None)]
items += [(f"p {lo:.0f}-{hi:.0f} mm [MPa]", "bands", i) for i, (lo, hi) in enumerate(bands)]
for label, key, index in items:
    mh, sh = summary("half", key, index)
    mf, sf = summary("full", key, index)
    print(f"{label:22s} half {mh:8.3f} ({sh:6.3f})  full {mf:8.3f} ({sf:6.3f})  "
          f"diff {mf - mh:+8.3f} = {(mf - mh) / sh if sh > 0 else float('nan'):+5.2f} sd(half)")
PY
