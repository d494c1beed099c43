#include "usvtrack/studies/execution/mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>
#include "usvtrack/studies/execution/mpi_communicator.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"

namespace usv {

namespace {

struct SessionState {
  bool active = false;
  int rank = 0;
  int size = 1;
  int node_ranks = 1;
  bool multiple = false;
  MPI_Comm comm = MPI_COMM_NULL;
};

SessionState state;

long env_long(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::strtol(value, nullptr, 10) : 0;
}

// The launchers' own variables: Open MPI's mpirun, MPICH's Hydra (PMI), PMIx (srun). The size
// is read before MPI_Init, so that a job of one process does not pay for it.
bool launched_with_several_processes() {
  if (env_long("OMPI_COMM_WORLD_SIZE") > 1 || env_long("PMI_SIZE") > 1) return true;
  return std::getenv("PMIX_RANK") != nullptr && env_long("SLURM_NTASKS") > 1;
}

}  // namespace

MpiSession::MpiSession() {
  if (state.active || !launched_with_several_processes()) return;
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided);
  state.active = true;
  state.multiple = provided >= MPI_THREAD_MULTIPLE;
  // A communicator of its own: the study's messages never meet anyone else's.
  MPI_Comm_dup(MPI_COMM_WORLD, &state.comm);
  MPI_Comm_rank(state.comm, &state.rank);
  MPI_Comm_size(state.comm, &state.size);
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(state.comm, MPI_COMM_TYPE_SHARED, state.rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &state.node_ranks);
  MPI_Comm_free(&node);
}

MpiSession::~MpiSession() {
  if (!state.active) return;
  MPI_Comm_free(&state.comm);
  MPI_Finalize();
  state = SessionState{};
}

int MpiSession::rank() { return state.rank; }
int MpiSession::size() { return state.size; }
int MpiSession::ranks_on_this_node() { return state.node_ranks; }
bool MpiSession::threads_may_communicate() { return state.multiple; }

MPI_Comm study_communicator() { return state.comm; }

unsigned threads_per_rank(unsigned jobs) {
  if (jobs > 0) return jobs;
  const unsigned share = resolve_jobs(0) / static_cast<unsigned>(state.node_ranks);
  return share > 0 ? share : 1;
}

}  // namespace usv
