# Sourced by the MPI tests: launch=(mpiexec -n $ranks ...). Open MPI refuses to start more
# processes than cores, or to run as root, unless told.
launch=("$mpiexec" -n "$ranks")
if "$mpiexec" --version 2>&1 | grep -q -e "Open MPI" -e "OpenRTE"; then
  launch+=(--oversubscribe)
  [ "$(id -u)" -ne 0 ] || launch+=(--allow-run-as-root)
fi
