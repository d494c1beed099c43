#include "studies/cli/distributed_command.hpp"

#include "core/errors.hpp"
#include "studies/cli/command_registry.hpp"
#include "studies/study/mpi_dispatch.hpp"
#include "studies/study/mpi_session.hpp"

namespace usv::cli {

int run_study_command(int argc, char** argv, int (*command)(int, char**)) {
  const MpiSession session;
  if (!MpiSession::is_root()) return serve_studies();
  int status = exit_run_failed;
  try {
    status = command(argc, argv);
  } catch (const ConfigError&) {
    end_studies(exit_bad_input);  // the statuses main gives these exceptions
    throw;
  } catch (...) {
    end_studies(exit_run_failed);
    throw;
  }
  end_studies(status);
  return status;
}

}  // namespace usv::cli
