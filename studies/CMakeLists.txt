add_library(usvtrack_studies OBJECT
  ini.cpp
  json_writer.cpp
  json_reader.cpp
  data_files.cpp
  result_fields.cpp
  scenario.cpp
  run.cpp
  atomic_file.cpp
  file_checksum.cpp
  output_dir.cpp
  plugin_loader.cpp
  study/thread_pool.cpp
  study/progress.cpp
  study/grid.cpp
  study/study_runs.cpp
  study/study_runner.cpp
  study/run_dispatch.cpp
  study/study_messages.cpp
  study/interrupt.cpp
  study/study_journal.cpp
  study/metrics_table.cpp
  study/study_manifest.cpp
  study/statistics.cpp
  study/controller_variant.cpp
  study/compare.cpp
  study/comparative_claims.cpp
  study/sweep.cpp
  study/montecarlo.cpp
  study/error_envelope.cpp
  study/reproduce_plan.cpp
  study/reproduce.cpp
  study/plotting.cpp
  study/work_precision.cpp
  study/study_cli.cpp
  cli/commands.cpp
  cli/compare_command.cpp
  cli/sweep_command.cpp
  cli/montecarlo_command.cpp
  cli/reproduce_command.cpp
  cli/distributed_command.cpp
  verify/lyapunov_trace.cpp
  verify/claims.cpp
  verify/claims_report.cpp
  verify/cross_run.cpp
  verify/verify.cpp
  cli/verify_command.cpp
  cli/waves_command.cpp
  cli/work_precision_command.cpp
  cli/command_registry.cpp)
target_link_libraries(usvtrack_studies PRIVATE usvtrack_headers usvtrack_warnings
  SUNDIALS::cvodes Boost::program_options Threads::Threads OpenSSL::Crypto nlohmann_json::nlohmann_json)
# The MPI dispatcher, or its stand-in for a build without MPI (a job of one process).
if(USVTRACK_MPI)
  target_sources(usvtrack_studies PRIVATE study/mpi_session.cpp study/mpi_dispatch.cpp)
  target_link_libraries(usvtrack_studies PRIVATE MPI::MPI_CXX)
else()
  target_sources(usvtrack_studies PRIVATE study/mpi_none.cpp)
endif()
