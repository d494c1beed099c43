#pragma once
// A study command inside an MPI job (studies/execution/mpi_dispatch.hpp). Rank 0 runs the command:
// it alone reads the options, prepares the output directory and writes the study's files, and
// it announces each study to the other ranks. Every other rank serves those studies and exits
// with rank 0's status. Outside a job, or in a build without MPI, this is the command itself.
//     USVTRACK_REGISTER_COMMAND(sweep, "...", distributed<command_sweep>)
namespace usv::cli {

int run_study_command(int argc, char** argv, int (*command)(int, char**));

template <int (*Command)(int, char**)>
int distributed(int argc, char** argv) {
  return run_study_command(argc, argv, Command);
}

}  // namespace usv::cli
