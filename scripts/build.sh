#!/usr/bin/env bash
# Configures and builds usvtrack in build/ (Release, -j2). Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
[[ "${CI:-}" == "true" ]] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DUSVTRACK_WERROR="$werror" "$@" >/dev/null
cmake --build build -j2
