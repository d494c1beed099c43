#!/usr/bin/env bash
# Instruction counts of whole runs under valgrind's callgrind: repeatable where wall times are
# not (a loaded machine changes the seconds, not the instructions). Usage:
#   scripts/count_instructions.sh [BUILD_DIR] [--reproduce]
# Prints one line per run: instructions, steps, RHS evaluations. valgrind does not execute
# AVX-512, so the wave kernel runs its AVX2 clone here; the counts compare builds, not machines.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
cli="$build/usvtrack"
[[ -x "$cli" ]] || { echo "count_instructions.sh: no $cli; build first (scripts/build.sh)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "count_instructions.sh: valgrind is not installed" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

count() {  # name, then usvtrack arguments
  local name=$1; shift
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$cli" "$@" --out "$work/$name" >/dev/null 2>"$work/log"
  local ir
  ir=$(grep -o 'refs: *[0-9,]*' "$work/log" | tr -d ', ' | cut -d: -f2)
  if [[ -f "$work/$name/summary.json" ]]; then
    python3 - "$name" "$ir" "$work/$name/summary.json" <<'PY'
import json, sys
name, ir, path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
s = json.load(open(path))["solver"]
print(f"{name:32s} {ir:>15,d} instructions  {s['steps']:>7d} steps  {s['rhs_evals']:>8d} RHS evaluations")
PY
  else
    printf '%-32s %15s instructions\n' "$name" "$(printf "%'d" "$ir")"
  fi
}

count paper51_pt_ntsmc_50s run --config configs/paper-5.1.ini --set output.timeseries=false
count paper52_adaptive_40s run --config configs/paper-5.2.ini --set output.timeseries=false --set simulation.duration=40
if [[ "${2:-}" == "--reproduce" ]]; then
  count reproduce_without_figures reproduce --no-figures --quiet --jobs 1
fi
