#!/usr/bin/env bash
# Fails when a module includes a module it must not depend on (docs/architecture.md):
# core <- material <- fe, flc;  core <- dem;  dem, fe, flc <- coupling <- io <- app.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A forbidden=(
  [core]="material flc dem fe coupling io app"
  [material]="flc dem fe coupling io app"
  [flc]="dem fe coupling io app"
  [dem]="material flc fe coupling io app"
  [fe]="flc dem coupling io app"
  [coupling]="io app"
  [io]="app"
)
status=0
for module in "${!forbidden[@]}"; do
  [[ -d src/$module ]] || continue
  for other in ${forbidden[$module]}; do
    if grep -rn "#include \"$other/" "src/$module" >/dev/null 2>&1; then
      grep -rn "#include \"$other/" "src/$module" | sed "s/^/wrong-way include: /"
      status=1
    fi
  done
done
exit $status
