#!/usr/bin/env bash
# Installs the Debian packages usvtrack needs, if any is missing (run as root).
set -euo pipefail
packages=(build-essential cmake git pkg-config libsundials-dev libeigen3-dev libboost-program-options-dev
          catch2 libbenchmark-dev libssl-dev nlohmann-json3-dev python3-matplotlib python3-numpy python3-pandas
          pybind11-dev python3-dev python3-pytest
          libopenmpi-dev openmpi-bin procps
          clang-14 libclang-rt-14-dev
          libnlopt-cxx-dev python3-numba python3-nbconvert python3-ipykernel)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
