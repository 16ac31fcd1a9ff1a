#!/usr/bin/env bash
# `make bench`: runs every benchmark in BUILD_DIR/bench and then the LAMMPS comparison.
set -euo pipefail
build_dir=${1:-build}
cd "$(dirname "$0")/.."
for exe in "$build_dir"/bench/*; do
  [[ -x $exe && -f $exe ]] || continue
  echo "== $(basename "$exe")"
  "$exe"
done
if [[ -x bench/lammps/run.sh ]]; then
  echo "== bench/lammps/run.sh"
  bench/lammps/run.sh "$build_dir"
fi
