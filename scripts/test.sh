#!/usr/bin/env bash
# The whole test suite: set up, build, run every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j2
scripts/fuzz.sh      # libFuzzer on the config and wave-file readers, 30 s each (build-fuzz/, clang)
scripts/sanitize.sh  # the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/)
