#!/usr/bin/env bash
# Installs the Debian 12 packages ocp_group needs (run as root; skips what is already there).
set -euo pipefail
packages=(cmake ninja-build g++ libeigen3-dev libsundials-dev libyaml-cpp-dev catch2 libcli11-dev libfmt-dev
          python3 python3-dev python3-matplotlib python3-yaml python3-numpy python3-pytest python3-pil
          pybind11-dev coinor-libipopt-dev pkg-config libopenblas0-pthread
          libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
