# Studies across the ranks of an MPI job, against the same study on one thread (docs/SCALING.md).
# Ranks beyond the machine's cores are oversubscribed: the results must not depend on it.
# Label mpi: scripts/sanitize.sh runs these without leak checking (see there).
set(_cli $<TARGET_FILE:usvtrack_cli>)
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/same_as_threads.sh)
foreach(_case "sweep;2" "sweep;3" "montecarlo;2" "ensemble;2")
  list(GET _case 0 _kind)
  list(GET _case 1 _ranks)
  set(_article "a")
  if(_kind STREQUAL "ensemble")
    set(_article "an")
  endif()
  set(_name "${_article} ${_kind} on ${_ranks} MPI ranks writes the same outputs as on one thread")
  add_test(NAME "${_name}" COMMAND bash ${_script} ${_cli} ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} ${_ranks} ${_kind})
  set_tests_properties("${_name}" PROPERTIES TIMEOUT 300 LABELS mpi)
endforeach()

set(_name "a rank killed in the middle of an MPI study ends the job and --resume finishes the study")
add_test(NAME "${_name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rank_killed_then_resumed.sh ${_cli} ${PROJECT_SOURCE_DIR}
  ${MPIEXEC_EXECUTABLE})
set_tests_properties("${_name}" PROPERTIES TIMEOUT 300 LABELS mpi)

set(_name "a bad value under mpirun exits with status 2, is reported once and writes nothing")
add_test(NAME "${_name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${_cli} ${PROJECT_SOURCE_DIR}
  ${MPIEXEC_EXECUTABLE})
set_tests_properties("${_name}" PROPERTIES TIMEOUT 120 LABELS mpi)

set(_name "the ranks of an MPI study run the config rank 0 read and open no config file themselves")
add_test(NAME "${_name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/config_from_rank0.sh ${_cli} ${PROJECT_SOURCE_DIR}
  ${MPIEXEC_EXECUTABLE})
set_tests_properties("${_name}" PROPERTIES TIMEOUT 300 LABELS mpi)
