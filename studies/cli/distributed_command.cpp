#include "usvtrack/studies/cli/distributed_command.hpp"

#include <iostream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/execution/mpi_dispatch.hpp"
#include "usvtrack/studies/execution/mpi_session.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"

namespace usv::cli {

int run_study_command(int argc, char** argv, int (*command)(int, char**)) {
  const MpiSession session;
  if (!MpiSession::is_root()) return serve_studies();
  int status = exit_run_failed;
  try {
    status = command(argc, argv);
    wait_here_if_ending();
  } catch (const ConfigError& e) {
    // Said here, as main would say it, before the other ranks are let go: once one of them exits
    // with a non-zero status, mpirun may end this process before main prints anything.
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: " << e.what() << std::endl;
    end_studies(exit_bad_input);
    return exit_bad_input;
  } catch (const IoError& e) {
    wait_here_if_ending();
    roll_back_output_dirs();
    std::cerr << "usvtrack: I/O error: " << e.what() << std::endl;
    end_studies(exit_io_error);
    return exit_io_error;
  } catch (...) {
    wait_here_if_ending();
    end_studies(exit_run_failed);
    throw;
  }
  end_studies(status);
  return status;
}

}  // namespace usv::cli
