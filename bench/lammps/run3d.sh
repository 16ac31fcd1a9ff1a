#!/usr/bin/env bash
# Runs the 3D DEM reference bench in hgmf and in LAMMPS, one after the other, one thread
# each, on the same initial bed (dem_bench3d writes it as a LAMMPS data file and prints the
# LAMMPS variables of the same physics), runs LAMMPS a second time, untimed, keeping the
# walls' forces, compares those and the kinetic energy at the end with ours, and prints
# ours over LAMMPS's particle-steps per second; the last line is `ratio_vs_lammps_3d X`.  Usage: bench/lammps/run3d.sh [BUILD_DIR]
# Environment: STEPS (default 2000).  Needs Debian's lammps package (`lmp`).
set -euo pipefail
build_dir=${1:-build}
steps=${STEPS:-2000}
here=$(cd "$(dirname "$0")" && pwd)
bench="$build_dir/bench/dem_bench3d"
[[ -x $bench ]] || { echo "run3d.sh: $bench not built" >&2; exit 2; }
command -v lmp >/dev/null || { echo "run3d.sh: lmp (Debian package lammps) not found" >&2; exit 2; }
(( steps > 1 )) || { echo "run3d.sh: STEPS must be at least 2" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Making and relaxing the bed (once; then it is read from its cache) would count in the
# peak memory figure: make it first, in a run of its own.
if [[ ! -f $build_dir/bench/dem_bench3d_bed.cache ]]; then
  echo "== hgmf dem_bench3d: making the bed (once, about 40 s)"
  "$bench" --threads 1 --steps 1 >/dev/null
fi
echo "== hgmf dem_bench3d, 1 thread, $steps steps"
"$bench" --threads 1 --steps "$steps" --lammps-data "$work/bed.data" | tee "$work/hgmf.txt"
value() { awk -v key="$1" '$1 == key {print $2}' "$work/hgmf.txt"; }
ours=$(value particle_steps_per_s)
ours_cpu=$(awk -F'[(]' '/^threads 1: wall/ {split($2, a, " "); print a[1]}' "$work/hgmf.txt")
read -r -a lammps_vars < <(sed -n 's/^lammps_vars //p' "$work/hgmf.txt")

echo "== LAMMPS ($(lmp -h | awk '/Large-scale/ {sub(/.*Simulator - /, ""); print; exit}')), 1 MPI task, 1 OpenMP thread, $steps steps"
lammps_run() {  # lammps_run CHECK LOG
  (cd "$work" && OMP_NUM_THREADS=1 lmp -in "$here/in.bench3d" -var data "$work/bed.data" \
     -var steps "$steps" -var check "$1" "${lammps_vars[@]}" -log "$2" -screen none)
}
lammps_run 0 "$work/log.lammps"
# LAMMPS's own timing breakdown of the timed run (the log's last block).
awk '/^Loop time/ {block = ""} /^Loop time/, /^Other/ {block = block $0 "\n"} END {printf "%s", block}' \
  "$work/log.lammps"
grep -E '^(Neighbor list builds|Dangerous builds)' "$work/log.lammps" | tail -2 || true
read -r loop_time atoms < <(awk '/^Loop time of/ {t = $4; a = $(NF-1)} END {print t, a}' "$work/log.lammps")
lammps=$(python3 -c "print($atoms * $steps / $loop_time)")
cpu_share=$(awk '/% CPU use/ {sub(/%/, "", $1); s = $1 / 100} END {print s}' "$work/log.lammps")
lammps_cpu=$(python3 -c "print($lammps / $cpu_share)")

# The same physics: the same LAMMPS run again, keeping the walls' forces (in.bench3d,
# check = 1); its thermo line of step `steps` holds the forces our last step evaluated
# (ours ran 1 + steps steps).  Tolerance 1 %.
echo "== LAMMPS again for the physics check (wall forces kept; not timed)"
lammps_run 1 "$work/log.check"
read -r l_top l_bottom l_kinetic < <(awk -v s="$steps" '$1 == s && NF == 7 {print $6, $7, $5}' "$work/log.check" | tail -1)
echo "physics check after $steps steps (hgmf / LAMMPS):"
python3 - "$(value top_wall_force_N)" "$l_top" "$(value bottom_wall_force_N)" "$l_bottom" \
  "$(value kinetic_energy_J)" "$l_kinetic" <<'PY'
import sys
ours_top, lammps_top, ours_bottom, lammps_bottom, ours_ke, lammps_ke = map(float, sys.argv[1:])
worst = 0.0
for name, ours, lammps in (("top_wall_force_N", ours_top, lammps_top),
                           ("bottom_wall_force_N", ours_bottom, lammps_bottom),
                           ("kinetic_energy_J", ours_ke, lammps_ke)):
    difference = (ours - lammps) / lammps
    if name != "kinetic_energy_J":
        worst = max(worst, abs(difference))
    print(f"  {name} {ours:.6g} / {lammps:.6g} ({100 * difference:+.3f} %)")
print("physics_check %s (wall forces within 1 %%: worst %.3f %%)" %
      ("ok" if worst < 0.01 else "FAILED", 100 * worst))
PY
echo "lammps_particle_steps_per_s $lammps"
echo "hgmf_particle_steps_per_s $ours"
echo "lammps_particle_steps_per_cpu_s $lammps_cpu"
echo "hgmf_particle_steps_per_cpu_s $ours_cpu"
awk '/^peak memory/ {print "hgmf_peak_bytes_per_particle", $6}' "$work/hgmf.txt"
python3 -c "print('ratio_vs_lammps_3d_cpu_time %.3f' % ($ours_cpu / $lammps_cpu))"
python3 -c "print('ratio_vs_lammps_3d %.3f' % ($ours / $lammps))"
