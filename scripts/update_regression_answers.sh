#!/usr/bin/env bash
# Rewrites tests/regression/answers/*.json: runs every case of tests/regression/cases.txt with
# the built usvtrack and keeps its summary.json. Run it after a change that is meant to move
# published numbers (solver defaults, a corrected equation), and commit the answers with it.
#   scripts/update_regression_answers.sh            builds build/ first (scripts/build.sh)
#   scripts/update_regression_answers.sh BUILD_DIR  uses BUILD_DIR/usvtrack as it is
set -euo pipefail
cd "$(dirname "$0")/.."
if (($# == 0)); then
  scripts/build.sh
  cli=build/usvtrack
else
  cli="$1/usvtrack"
fi
[[ -x "$cli" ]] || { echo "update_regression_answers: no executable $cli" >&2; exit 2; }
answers=tests/regression/answers
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$answers"
while read -r name config overrides; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  args=()
  for kv in $overrides; do args+=(--set "$kv"); done
  echo "update_regression_answers: $name"
  "$cli" run --config "$config" "${args[@]}" --out "$scratch/$name" >/dev/null
  cp "$scratch/$name/summary.json" "$answers/$name.json.tmp"
  mv "$answers/$name.json.tmp" "$answers/$name.json"
done < tests/regression/cases.txt
echo "update_regression_answers: wrote $(ls "$answers"/*.json | wc -l) answers in $answers"
