#!/usr/bin/env bash
# A rank killed (SIGKILL) in the middle of an MPI study ends the job; the runs rank 0 had received
# are in the journal, and the same mpirun command with --resume finishes the study with the same
# runs.csv and study.json as the study run on one thread without interruption.
# usage: rank_killed_then_resumed.sh USVTRACK SOURCE_DIR MPIEXEC
set -euo pipefail
cli=$1
source=$2
mpiexec=$3
ranks=2
work=$(mktemp -d "${TMPDIR:-/tmp}/usvtrack-mpi-kill.XXXXXX")
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/launch.sh"

study=(sweep --no-figures --config "$source/configs/paper-5.1.ini" --controller pt-ntsmc --grid pt-ntsmc.predefined_time=1,2
       --grid solver.max_steps=100000..100029 --set simulation.duration=20 --set output.timeseries=false --jobs 1)
"$cli" "${study[@]}" --out "$work/threads" > "$work/threads.log" 2>&1 || { cat "$work/threads.log"; exit 1; }

"${launch[@]}" "$cli" "${study[@]}" --out "$work/mpi" > "$work/killed.log" 2>&1 &
launcher=$!
# Rank 1 is the child of the launcher whose environment says so (Open MPI starts the ranks itself).
victim=
for _ in $(seq 1 600); do
  if [ -z "$victim" ]; then
    for pid in $(pgrep -P "$launcher" || true); do
      if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then victim=$pid; fi
    done
  fi
  # Kill once a few runs are journaled (one line each after the header), long before the end.
  if [ -n "$victim" ] && [ -f "$work/mpi/journal" ] && [ "$(wc -l < "$work/mpi/journal")" -ge 6 ]; then break; fi
  sleep 0.05
done
[ -n "$victim" ] || { echo "rank 1 was not found among the launcher's children"; kill "$launcher"; exit 1; }
kill -9 "$victim"
if wait "$launcher"; then echo "the job went on after a rank was killed:"; cat "$work/killed.log"; exit 1; fi
[ ! -f "$work/mpi/runs.csv" ] || { echo "an interrupted study wrote runs.csv"; exit 1; }
journaled=$(($(wc -l < "$work/mpi/journal") - 1))
[ "$journaled" -lt 60 ] || { echo "every run was journaled before the kill: the test proves nothing"; exit 1; }

"${launch[@]}" "$cli" "${study[@]}" --resume --out "$work/mpi" > "$work/resumed.log" 2>&1 \
  || { echo "the resumed study failed:"; cat "$work/resumed.log"; exit 1; }
grep -q "resuming: $journaled of 60 runs" "$work/resumed.log" || { echo "the resume did not start from the journal:"; cat "$work/resumed.log"; exit 1; }
for f in runs.csv study.json; do
  cmp "$work/threads/$f" "$work/mpi/$f" || { echo "$f differs after the resume"; exit 1; }
done
python3 "$(dirname "$0")/same_summaries.py" "$work/threads" "$work/mpi" 60
echo "killed rank 1 with $journaled of 60 runs journaled; the resumed study matches"
