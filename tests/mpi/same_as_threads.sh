#!/usr/bin/env bash
# A study run across the ranks of an MPI job writes what the same study writes on one thread:
# runs.csv and study.json byte for byte (and statistics.csv for a montecarlo), and every run's
# summary.json apart from its wall-clock times. Only rank 0 reports (one summary line on stdout),
# and rank 0's closing line on stderr counts the runs of every rank: they add up to the study, and
# the other ranks ran some of them (each run takes ~20 ms, the other ranks start ~2 ms per run later).
# usage: same_as_threads.sh USVTRACK SOURCE_DIR MPIEXEC RANKS sweep|montecarlo|ensemble
set -euo pipefail
cli=$1
source=$2
mpiexec=$3
ranks=$4
kind=$5
work=$(mktemp -d "${TMPDIR:-/tmp}/usvtrack-mpi-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/launch.sh"

case $kind in
  sweep)  # 24 runs of unequal cost: the predefined time changes how hard the controller works
    study=(sweep --no-figures --config "$source/configs/paper-5.1.ini" --controller pt-ntsmc
           --grid pt-ntsmc.predefined_time=1,1.4,1.8,2.2,2.6,3
           --grid "initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6;1,-2.5,-2*pi/3;2,-4,-0.3"
           --set simulation.duration=3 --set output.timeseries=false)
    outputs=(runs.csv study.json)
    runs=24 ;;
  montecarlo)  # 12 realizations of the short-crested sea
    study=(montecarlo --no-figures --config "$source/configs/paper-5.2.ini" --controller pt-ntsmc --seeds 12 --first-seed 5
           --set simulation.duration=0.5 --set output.timeseries=false)
    outputs=(runs.csv study.json statistics.csv envelope.csv)
    runs=12 ;;
  ensemble)  # a paired comparison of two controllers over 6 members of a Latin hypercube
    study=(ensemble --no-figures --config "$source/configs/paper-5.2.ini" --members 6 --design lhs --seed 5
           --vary "initial.eta.x ~ uniform(-3, 3)" --vary "waves.seed ~ integer(1, 1000000)"
           --controllers "pt-ntsmc,ftsmc[anti_windup=conditional]" --claim "pt-ntsmc reduces iae_x by at least 5%"
           --set simulation.duration=0.5 --set output.timeseries=false)
    outputs=(runs.csv study.json statistics.csv comparison.csv claims.csv)
    runs=12 ;;
  *) echo "unknown study kind '$kind'"; exit 2 ;;
esac

if ! "$cli" "${study[@]}" --jobs 1 --out "$work/threads" > "$work/threads.log" 2>&1; then
  echo "the threaded study failed:"; cat "$work/threads.log"; exit 1
fi
if ! "${launch[@]}" "$cli" "${study[@]}" --jobs 1 --out "$work/mpi" > "$work/mpi.log" 2> "$work/mpi.err"; then
  echo "the MPI study failed:"; cat "$work/mpi.log" "$work/mpi.err"; exit 1
fi

for f in "${outputs[@]}"; do
  if ! cmp "$work/threads/$f" "$work/mpi/$f"; then
    echo "$f differs between one thread and $ranks ranks"; diff "$work/threads/$f" "$work/mpi/$f" | head -20; exit 1
  fi
done
python3 "$(dirname "$0")/same_summaries.py" "$work/threads" "$work/mpi" "$runs"

# Rank 0 alone writes the report; the closing line shows the runs spread over every rank.
lines=$(grep -c "^$kind: " "$work/mpi.log" || true)
[ "$lines" -eq 1 ] || { echo "expected one summary line from rank 0, got $lines:"; cat "$work/mpi.log"; exit 1; }
spread=$(grep "runs on $ranks MPI ranks; runs per rank:" "$work/mpi.err" || true)
[ -n "$spread" ] || { echo "no closing line of the coordinator:"; cat "$work/mpi.err"; exit 1; }
echo "$spread"
counts=${spread#*runs per rank:}
read -r -a per_rank <<< "${counts%%;*}"
[ "${#per_rank[@]}" -eq "$ranks" ] || { echo "expected $ranks counts: $spread"; exit 1; }
total=0
for n in "${per_rank[@]}"; do total=$((total + n)); done
[ "$total" -eq "$runs" ] || { echo "the ranks ran $total runs, the study has $runs"; exit 1; }
[ "$total" -gt "${per_rank[0]}" ] || { echo "rank 0 ran every run: $spread"; exit 1; }
