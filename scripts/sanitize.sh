#!/usr/bin/env bash
# Builds everything (library, CLI, tests, test plugins) with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ and runs the whole CTest suite under them. Any
# finding (memory error, leak, undefined behaviour) fails the test that hit it.
# Extra arguments go to ctest (for example -R regression).
set -euo pipefail
cd "$(dirname "$0")/.."
werror=OFF
[[ "${CI:-}" == "true" ]] && werror=ON
start=$(date +%s)
# -O1: fast enough to run the suite, little enough inlining for readable reports; -g1: file and
# line in every stack frame of a report, at less build time than full debug information.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DUSVTRACK_SANITIZE=ON -DUSVTRACK_BUILD_BENCH=OFF -DUSVTRACK_WERROR="$werror" >/dev/null
cmake --build build-asan -j2
built=$(date +%s)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:detect_invalid_pointer_pairs=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j2 --timeout 900 -LE "mpi|docs" "$@"
# Under mpirun, Open MPI unloads its components (dlopen'ed plugins) before the process exits, so
# LeakSanitizer reports what they kept with no module left to name or suppress. The MPI tests
# run with ASan and UBSan but without the leak check.
mpi_tests=$(ctest --test-dir build-asan -N -L mpi)
if [[ "$mpi_tests" != *"Total Tests: 0"* ]]; then
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --test-dir build-asan --output-on-failure -j2 --timeout 900 -L mpi "$@"
fi
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
