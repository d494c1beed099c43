#!/usr/bin/env bash
# Rewrites tests/regression/answers/*.json after a change that is meant to move published numbers
# (solver defaults, a corrected equation): runs every case of tests/regression/cases.txt with the
# built usvtrack, prints every number that moves (old, new, relative change), keeps the new
# summaries, and records the reason beside them in tests/regression/answers/REASONS.md with the
# digest of the answers. The regression test checks that the answers are those the last entry
# of REASONS.md records, so answers copied in without a reason fail it.
#   scripts/update_regression_answers.sh --reason "what changed and why it is right" [BUILD_DIR]
# BUILD_DIR (default build/, built first with scripts/build.sh) holds the usvtrack to run.
set -euo pipefail
cd "$(dirname "$0")/.."
reason=""
build=""
while (($#)); do
  case $1 in
    --reason) reason=${2:-}; shift 2 ;;
    *) build=$1; shift ;;
  esac
done
if [[ -z "${reason// }" ]]; then
  echo "update_regression_answers: --reason \"...\" is required: say what changed and why the new numbers are right" >&2
  exit 2
fi
if [[ -z "$build" ]]; then
  scripts/build.sh
  build=build
fi
cli="$build/usvtrack"
[[ -x "$cli" ]] || { echo "update_regression_answers: no executable $cli" >&2; exit 2; }
answers=tests/regression/answers
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$answers"
while read -r name config overrides; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  args=()
  for kv in $overrides; do args+=(--set "$kv"); done
  "$cli" run --config "$config" "${args[@]}" --out "$scratch/$name" >/dev/null
done < tests/regression/cases.txt
python3 scripts/regression_answers.py "$answers" "$scratch" "$reason"
