#!/usr/bin/env bash
# Runs the DEM reference bench in hgmf and in LAMMPS, one after the other, one thread
# each, on the same initial bed (dem_bench writes it as a LAMMPS data file), and prints
# ours over LAMMPS's particle-steps per second.  Usage: bench/lammps/run.sh [BUILD_DIR]
# Environment: STEPS (default 2000).  Needs Debian's lammps package (`lmp`).
set -euo pipefail
build_dir=${1:-build}
steps=${STEPS:-2000}
here=$(cd "$(dirname "$0")" && pwd)
bench="$build_dir/bench/dem_bench"
[[ -x $bench ]] || { echo "run.sh: $bench not built" >&2; exit 2; }
command -v lmp >/dev/null || { echo "run.sh: lmp (Debian package lammps) not found" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "== hgmf dem_bench, 1 thread, $steps steps"
"$bench" --threads 1 --steps "$steps" --lammps-data "$work/bed.data" | tee "$work/hgmf.txt"
ours=$(awk '/^particle_steps_per_s/ {print $2}' "$work/hgmf.txt")
ours_cpu=$(awk -F'[(]' '/^threads 1: wall/ {split($2, a, " "); print a[1]}' "$work/hgmf.txt")

# gamma_n = 2 zeta sqrt(kn / m_eff) for zeta = 0.2 and two disks of the middle size
# (d = 0.3125 mm, m = 2600 pi r^2 per metre of depth): LAMMPS's dashpot is per unit
# effective mass, ours per contact, so the damping ratio of other pairs differs a little.
gamman=$(python3 -c "import math; m=2600*math.pi*(0.3125e-3/2)**2; print(2*0.2*math.sqrt(2.5e8/(m/2)))")
echo "== LAMMPS ($(lmp -h | awk '/Large-scale/ {sub(/.*Simulator - /, ""); print; exit}')), 1 MPI task, 1 OpenMP thread, $steps steps, gamma_n $gamman 1/s"
(cd "$work" && OMP_NUM_THREADS=1 lmp -in "$here/in.bench" -var data "$work/bed.data" \
   -var steps "$steps" -var gamman "$gamman" -log "$work/log.lammps" -screen none)
# LAMMPS's own timing breakdown of the run.
sed -n '/^Loop time/,/^Other/p' "$work/log.lammps"
grep -E '^(Neighbor list builds|Dangerous builds)' "$work/log.lammps" || true
read -r loop_time atoms < <(awk '/^Loop time of/ {print $4, $(NF-1)}' "$work/log.lammps")
lammps=$(python3 -c "print($atoms * $steps / $loop_time)")
cpu_share=$(awk '/% CPU use/ {sub(/%/, "", $1); print $1 / 100; exit}' "$work/log.lammps")
lammps_cpu=$(python3 -c "print($lammps / $cpu_share)")
echo "lammps_particle_steps_per_s $lammps"
echo "hgmf_particle_steps_per_s $ours"
# On a loaded machine the wall-clock figures depend on what else runs; per CPU-second of
# each process they depend much less (LAMMPS reports its CPU share, dem_bench its CPU time).
echo "lammps_particle_steps_per_cpu_s $lammps_cpu"
echo "hgmf_particle_steps_per_cpu_s $ours_cpu"
python3 -c "print('ratio_vs_lammps_cpu_time %.3f' % ($ours_cpu / $lammps_cpu))"
python3 -c "print('ratio_vs_lammps %.3f' % ($ours / $lammps))"
