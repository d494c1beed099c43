# The application library: everything a study command does on top of the simulation library,
# one folder per concept (docs/ARCHITECTURE.md):
#   records/    the records several folders share: a run of a study and its result, its metrics
#   setup/      a scenario from config files and --set, controller variants, plugins loaded
#   storage/    files written whole, journals, manifests, JSON and CSV text, digests, the data files found
#   execution/  one run, and the runs of a study on threads or MPI ranks
#   drivers/    compare, sweep, montecarlo, ensemble, reproduce, work-precision
#   reports/    tables, statistics, error envelopes, figures
#   claims/     the Lyapunov and comparative claims of the paper checked on runs
#   cli/        the commands of the usvtrack executable
# Each folder is an object library compiled with the include root of the folders it may use
# (usvtrack_layer, CMakeLists.txt): the whole simulation library and the studies/ folders below it
# in this order, each folder using only those before it.
#   records    -
#   setup      -
#   storage    records
#   execution  records setup storage
#   reports    records setup storage execution
#   claims     records setup storage execution reports
#   drivers    records setup storage execution reports claims
#   cli        all of studies
add_library(usvtrack_studies_dependencies INTERFACE)
target_link_libraries(usvtrack_studies_dependencies INTERFACE usvtrack_warnings SUNDIALS::cvodes
  Boost::program_options Threads::Threads OpenSSL::Crypto nlohmann_json::nlohmann_json NLopt::nlopt)
set(USVTRACK_STUDIES_FOLDERS records setup storage execution reports claims drivers cli)
add_library(usvtrack_studies_records OBJECT
  records/result_fields.cpp
  records/control_effort.cpp
  records/run_metrics.cpp)
usvtrack_layer(usvtrack_studies_records studies/records core models controllers integrators)
add_library(usvtrack_studies_setup OBJECT
  setup/controller_variant.cpp
  setup/ini.cpp
  setup/key_use.cpp
  setup/plugin_loader.cpp
  setup/scenario.cpp
  setup/scenario_settings.cpp
  setup/scenario_source.cpp)
usvtrack_layer(usvtrack_studies_setup studies/setup core models controllers integrators)
add_library(usvtrack_studies_storage OBJECT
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
  storage/write_scope.cpp)
usvtrack_layer(usvtrack_studies_storage studies/storage core models controllers integrators studies/records)
add_library(usvtrack_studies_execution OBJECT
  execution/child_process.cpp
  execution/grid.cpp
  execution/interrupt.cpp
  execution/messages.cpp
  execution/parallel_for.cpp
  execution/progress.cpp
  execution/run.cpp
  execution/run_dispatch.cpp
  execution/run_list.cpp
  execution/run_signals.cpp
  execution/study_fingerprint.cpp
  execution/study_plan.cpp
  execution/study_runner.cpp
  execution/summary_values.cpp
  execution/user_exit.cpp)
usvtrack_layer(usvtrack_studies_execution studies/execution core models controllers integrators studies/records studies/setup studies/storage)
add_library(usvtrack_studies_reports OBJECT
  reports/bootstrap.cpp
  reports/error_envelope.cpp
  reports/figures.cpp
  reports/metrics_table.cpp
  reports/sobol_indices.cpp
  reports/statistics.cpp)
usvtrack_layer(usvtrack_studies_reports studies/reports core models controllers integrators studies/records studies/setup studies/storage studies/execution)
add_library(usvtrack_studies_claims OBJECT
  claims/claim_formula.cpp
  claims/claim_run.cpp
  claims/claims.cpp
  claims/claims_report.cpp
  claims/formula_claims.cpp
  claims/comparative_claims.cpp
  claims/cross_run.cpp
  claims/lyapunov_trace.cpp
  claims/verify.cpp)
usvtrack_layer(usvtrack_studies_claims studies/claims core models controllers integrators studies/records studies/setup studies/storage studies/execution studies/reports)
add_library(usvtrack_studies_drivers OBJECT
  drivers/compare.cpp
  drivers/ensemble.cpp
  drivers/ensemble_design.cpp
  drivers/ensemble_draws.cpp
  drivers/ensemble_members.cpp
  drivers/ensemble_sensitivity.cpp
  drivers/falsify.cpp
  drivers/falsify_space.cpp
  drivers/fit.cpp
  drivers/montecarlo.cpp
  drivers/paired_comparison.cpp
  drivers/reproduce.cpp
  drivers/reproduce_plan.cpp
  drivers/study_plans.cpp
  drivers/study_tables.cpp
  drivers/sweep.cpp
  drivers/work_precision.cpp)
usvtrack_layer(usvtrack_studies_drivers studies/drivers core models controllers integrators studies/records studies/setup studies/storage studies/execution studies/reports studies/claims)
add_library(usvtrack_studies_cli OBJECT
  cli/claim_option.cpp
  cli/command_registry.cpp
  cli/commands.cpp
  cli/compare_command.cpp
  cli/distributed_command.cpp
  cli/ensemble_command.cpp
  cli/falsify_command.cpp
  cli/fit_command.cpp
  cli/montecarlo_command.cpp
  cli/reproduce_command.cpp
  cli/study_command.cpp
  cli/study_options.cpp
  cli/sweep_command.cpp
  cli/verify_command.cpp
  cli/waves_command.cpp
  cli/work_precision_command.cpp)
usvtrack_layer(usvtrack_studies_cli studies/cli core models controllers integrators studies/records studies/setup studies/storage studies/execution studies/reports studies/claims studies/drivers)
foreach(_folder ${USVTRACK_STUDIES_FOLDERS})
  target_link_libraries(usvtrack_studies_${_folder} PRIVATE usvtrack_studies_dependencies)
endforeach()
add_library(usvtrack_studies SHARED)
foreach(_folder ${USVTRACK_STUDIES_FOLDERS})
  target_sources(usvtrack_studies PRIVATE $<TARGET_OBJECTS:usvtrack_studies_${_folder}>)
endforeach()
target_link_libraries(usvtrack_studies PUBLIC usvtrack_simulation
  PRIVATE usvtrack_studies_dependencies ${CMAKE_DL_LIBS})
set_target_properties(usvtrack_studies PROPERTIES EXPORT_NAME studies INSTALL_RPATH "$ORIGIN"
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# The MPI dispatcher, or its stand-in for a build without MPI (a job of one process).
if(USVTRACK_MPI)
  target_sources(usvtrack_studies_execution PRIVATE execution/mpi_session.cpp execution/mpi_dispatch.cpp)
  target_link_libraries(usvtrack_studies_execution PRIVATE MPI::MPI_CXX)
  target_link_libraries(usvtrack_studies PRIVATE MPI::MPI_CXX)
else()
  target_sources(usvtrack_studies_execution PRIVATE execution/mpi_none.cpp)
endif()

# The data folder relative to the installed library (studies/storage/data_files.cpp): a relative
# path, so that the installed prefix can be moved.
file(RELATIVE_PATH _library_to_data ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/usvtrack)
set_source_files_properties(storage/data_files.cpp PROPERTIES
  COMPILE_DEFINITIONS "USVTRACK_LIBRARY_TO_DATA=\"${_library_to_data}\"")
