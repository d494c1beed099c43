#!/usr/bin/env bash
# Under mpirun a bad value is refused as without MPI: every rank exits with status 2, the message
# is printed once (by rank 0), and nothing is written.
# usage: bad_input.sh USVTRACK SOURCE_DIR MPIEXEC
set -uo pipefail
cli=$1
source=$2
mpiexec=$3
ranks=2
work=$(mktemp -d "${TMPDIR:-/tmp}/usvtrack-mpi-bad.XXXXXX")
trap 'rm -rf "$work"' EXIT
. "$(dirname "$0")/launch.sh"

"${launch[@]}" "$cli" sweep --no-figures --config "$source/configs/paper-5.1.ini" --controller pt-ntsmc \
  --grid pt-ntsmc.predefined_time=1,2 --set simulation.duration=-1 --out "$work/out" > "$work/log" 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "exit status $status, expected 2:"; cat "$work/log"; exit 1; }
messages=$(grep -c "simulation.duration.*out of range" "$work/log")
[ "$messages" -eq 1 ] || { echo "the error was printed $messages times:"; cat "$work/log"; exit 1; }
[ ! -e "$work/out" ] || { echo "a refused study created its output directory"; exit 1; }
