#!/usr/bin/env bash
# `make bench`: runs every benchmark in BUILD_DIR/bench and then the LAMMPS comparisons
# (2D: run.sh, 3D: run3d.sh).
set -euo pipefail
build_dir=${1:-build}
cd "$(dirname "$0")/.."
for exe in "$build_dir"/bench/*; do
  [[ -x $exe && -f $exe ]] || continue
  echo "== $(basename "$exe")"
  "$exe"
done
for comparison in bench/lammps/run.sh bench/lammps/run3d.sh; do
  [[ -x $comparison ]] || continue
  echo "== $comparison"
  "$comparison" "$build_dir"
done
