#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in build-fuzz/ (ASan + UBSan) and runs
# them (the config reader, wave files, JSON of run --from, the study journal, the MPI messages)
# each for FUZZ_SECONDS (default 30) from its seed corpus. New inputs go to build-fuzz/corpus/;
# a crash, sanitizer report or unexpected exception leaves its input in build-fuzz/findings/
# and fails the script. docs/RELIABILITY.md ("Fuzzing") has the longer runs.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-30}"
build=build-fuzz
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DUSVTRACK_FUZZ=ON -DUSVTRACK_BUILD_TESTS=OFF -DUSVTRACK_BUILD_BENCH=OFF -DUSVTRACK_MPI=OFF >/dev/null
cmake --build "$build" -j2 --target config_reader_fuzz wave_file_fuzz json_reader_fuzz journal_fuzz study_message_fuzz
mkdir -p "$build/findings"
for target in config_reader wave_file json_reader journal study_message; do
  mkdir -p "$build/corpus/$target"
  echo "fuzz: $target for ${seconds} s"
  # The first corpus folder receives new inputs; the seeds in tests/fuzz/corpus stay as they are.
  "$build/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="tests/fuzz/$target.dict" -artifact_prefix="$build/findings/$target-" \
    "$build/corpus/$target" "tests/fuzz/corpus/$target" 2>"$build/$target.log" ||
    { tail -n 60 "$build/$target.log"; echo "fuzz: $target found a problem (input in $build/findings/)"; exit 1; }
  grep -E "^(Done|stat::number_of_executed_units|stat::average_exec_per_sec)" "$build/$target.log" || true
done
