#!/usr/bin/env bash
# The whole test suite: set up, build, run every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh -DUSVTRACK_PYTHON=ON  # the suite includes the Python module: missing pybind11 is an error, not a skip
ctest --test-dir build --output-on-failure -j2
scripts/fuzz.sh      # libFuzzer on the readers of outside bytes (config, wave file, JSON, journal, MPI messages), 30 s each
scripts/sanitize.sh  # the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/)
