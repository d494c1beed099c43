# The application library: everything a study command does on top of the simulation library,
# one folder per concept (docs/ARCHITECTURE.md):
#   setup/      a scenario from config files and --set, plugins loaded
#   storage/    files written whole, journals, manifests, JSON and CSV text, digests, the data files found
#   execution/  one run, and the runs of a study on threads or MPI ranks
#   drivers/    compare, sweep, montecarlo, reproduce, work-precision
#   reports/    tables, statistics, error envelopes, figures
#   claims/     the Lyapunov and comparative claims of the paper checked on runs
#   cli/        the commands of the usvtrack executable
add_library(usvtrack_studies SHARED
  setup/ini.cpp
  setup/plugin_loader.cpp
  setup/key_use.cpp
  setup/scenario.cpp
  setup/scenario_settings.cpp
  storage/atomic_file.cpp
  storage/csv_text.cpp
  storage/data_files.cpp
  storage/file_checksum.cpp
  storage/finished_folder.cpp
  storage/journal.cpp
  storage/json_reader.cpp
  storage/json_writer.cpp
  storage/manifest.cpp
  storage/output_dir.cpp
  storage/output_record.cpp
  storage/study_folder.cpp
  storage/write_scope.cpp
  execution/child_process.cpp
  execution/grid.cpp
  execution/interrupt.cpp
  execution/messages.cpp
  execution/progress.cpp
  execution/result_fields.cpp
  execution/run.cpp
  execution/run_dispatch.cpp
  execution/run_list.cpp
  execution/study_runner.cpp
  execution/summary_values.cpp
  execution/parallel_for.cpp
  execution/user_exit.cpp
  drivers/compare.cpp
  drivers/controller_variant.cpp
  drivers/montecarlo.cpp
  drivers/reproduce.cpp
  drivers/reproduce_plan.cpp
  drivers/sweep.cpp
  drivers/work_precision.cpp
  reports/error_envelope.cpp
  reports/figures.cpp
  reports/metrics_table.cpp
  reports/statistics.cpp
  claims/claims.cpp
  claims/claims_report.cpp
  claims/comparative_claims.cpp
  claims/cross_run.cpp
  claims/lyapunov_trace.cpp
  claims/verify.cpp
  cli/command_registry.cpp
  cli/commands.cpp
  cli/compare_command.cpp
  cli/distributed_command.cpp
  cli/montecarlo_command.cpp
  cli/reproduce_command.cpp
  cli/study_options.cpp
  cli/sweep_command.cpp
  cli/verify_command.cpp
  cli/waves_command.cpp
  cli/work_precision_command.cpp)
target_link_libraries(usvtrack_studies PUBLIC usvtrack_simulation
  PRIVATE usvtrack_warnings SUNDIALS::cvodes Boost::program_options Threads::Threads OpenSSL::Crypto
          nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
set_target_properties(usvtrack_studies PROPERTIES EXPORT_NAME studies INSTALL_RPATH "$ORIGIN"
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# The MPI dispatcher, or its stand-in for a build without MPI (a job of one process).
if(USVTRACK_MPI)
  target_sources(usvtrack_studies PRIVATE execution/mpi_session.cpp execution/mpi_dispatch.cpp)
  target_link_libraries(usvtrack_studies PRIVATE MPI::MPI_CXX)
else()
  target_sources(usvtrack_studies PRIVATE execution/mpi_none.cpp)
endif()

# The data folder relative to the installed library (studies/storage/data_files.cpp): a relative
# path, so that the installed prefix can be moved.
file(RELATIVE_PATH _library_to_data ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/usvtrack)
set_source_files_properties(storage/data_files.cpp PROPERTIES
  COMPILE_DEFINITIONS "USVTRACK_LIBRARY_TO_DATA=\"${_library_to_data}\"")
