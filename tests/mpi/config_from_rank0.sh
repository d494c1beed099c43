#!/usr/bin/env bash
# The ranks of an MPI study run the config rank 0 read, and open no config file themselves: the
# config is a named pipe that can be read once (one writer, one read), so a rank that opened it
# again would wait for ever. The study runs to its end, other ranks run some of its runs, and its
# outputs are those of the same study on one thread.
# usage: config_from_rank0.sh USVTRACK SOURCE_DIR MPIEXEC
set -euo pipefail
cli=$1
source=$2
mpiexec=$3
ranks=2
work=$(mktemp -d "${TMPDIR:-/tmp}/usvtrack-mpi-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/launch.sh"
mkfifo "$work/c.ini"
# Each study is given the pipe's contents once.
serve_config_once() { cat "$source/configs/paper-5.1.ini" > "$work/c.ini" & }

study=(sweep --no-figures --config "$work/c.ini" --controller pt-ntsmc --grid pt-ntsmc.predefined_time=1,1.4,1.8,2.2,2.6,3
       --grid "initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6" --set simulation.duration=3 --set output.timeseries=false --jobs 1)
serve_config_once
if ! timeout 120 "$cli" "${study[@]}" --out "$work/threads" > "$work/threads.log" 2>&1; then
  echo "the threaded study failed (a second read of the config waits for ever):"; cat "$work/threads.log"; exit 1
fi
serve_config_once
if ! timeout 120 "${launch[@]}" "$cli" "${study[@]}" --out "$work/mpi" > "$work/mpi.log" 2> "$work/mpi.err"; then
  echo "the MPI study failed (a rank that reads the config again waits for ever):"; cat "$work/mpi.log" "$work/mpi.err"
  exit 1
fi
for f in runs.csv study.json; do
  if ! cmp "$work/threads/$f" "$work/mpi/$f"; then
    echo "$f differs between one thread and $ranks ranks"; diff "$work/threads/$f" "$work/mpi/$f" | head -20; exit 1
  fi
done
python3 "$(dirname "$0")/same_summaries.py" "$work/threads" "$work/mpi" 12
spread=$(grep "runs on $ranks MPI ranks; runs per rank:" "$work/mpi.err" || true)
echo "$spread"
counts=${spread#*runs per rank:}
read -r -a per_rank <<< "${counts%%;*}"
[ "${#per_rank[@]}" -eq "$ranks" ] && [ "${per_rank[1]}" -gt 0 ] || { echo "rank 1 ran no run: $spread"; exit 1; }
