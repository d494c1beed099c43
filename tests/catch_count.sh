#!/usr/bin/env bash
# Every Catch2 test case is one CTest entry that runs it: a name CTest splits (a ';' in it) or
# mangles would give entries that match no test, and Catch2 exits 0 on an empty match unless
# told otherwise (the entries run with --warn NoTests). Compares the count of the test cases the
# executable holds with the count of CTest entries labelled catch, and names the difference.
# usage: catch_count.sh TEST_EXECUTABLE BUILD_DIR
set -euo pipefail
exe=$1
build=$2
# Catch2 v2 exits with the number of test cases listed (at most 255), not 0.
listed=$("$exe" --list-test-names-only) || true
catch_names=$(printf '%s\n' "$listed" | sed '/^$/d' | sort)
if [[ -z "$catch_names" ]]; then
  echo "$exe listed no test cases"
  exit 1
fi
ctest_names=$(ctest --test-dir "$build" -N -L '^catch$' | sed -n 's/^ *Test *#[0-9]*: //p' | sort)
n_catch=$(printf '%s\n' "$catch_names" | grep -c .)
n_ctest=$(printf '%s\n' "$ctest_names" | grep -c .)
if [[ "$n_catch" != "$n_ctest" ]] || [[ "$catch_names" != "$ctest_names" ]]; then
  echo "Catch2 holds $n_catch test cases, CTest runs $n_ctest entries labelled catch"
  diff <(printf '%s\n' "$catch_names") <(printf '%s\n' "$ctest_names") | head -20
  exit 1
fi
echo "$n_catch Catch2 test cases, $n_ctest CTest entries: each test case is one entry"
