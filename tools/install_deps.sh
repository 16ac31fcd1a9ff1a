#!/usr/bin/env bash
# Installs the Debian packages hgmf needs, non-interactively; does nothing when they are
# all present.  `install_deps.sh bench` adds what the benchmarks need (LAMMPS).
set -euo pipefail

packages=(cmake ninja-build g++ pkg-config libtomlplusplus-dev libcli11-dev libfmt-dev
          libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
          python3 python3-numpy python3-matplotlib clang-format chromium)
if [[ "${1:-}" == bench ]]; then
  packages+=(lammps)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
