// A build without MPI (USVTRACK_MPI off): every process is rank 0 of a job of one, so studies
// take the threaded dispatcher and the functions below that only a job would call are never
// reached.
#include <cstdlib>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/mpi_dispatch.hpp"
#include "usvtrack/studies/execution/mpi_session.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"

namespace usv {

namespace {

long env_long(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::strtol(value, nullptr, 10) : 0;
}

}  // namespace

// Under mpirun every process of this build would run the whole study into the same folder.
MpiSession::MpiSession() {
  if (env_long("OMPI_COMM_WORLD_SIZE") > 1 || env_long("PMI_SIZE") > 1)
    throw ConfigError("this usvtrack was built without MPI (USVTRACK_MPI off), so under mpirun every process would "
                      "run the whole study; allowed: one process (no mpirun), or a build with -DUSVTRACK_MPI=ON");
}
MpiSession::~MpiSession() = default;
int MpiSession::rank() { return 0; }
int MpiSession::size() { return 1; }
int MpiSession::ranks_on_this_node() { return 1; }
bool MpiSession::threads_may_communicate() { return false; }

unsigned threads_per_rank(unsigned jobs) { return resolve_jobs(jobs); }

void dispatch_mpi(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                  const RunFinished& finished) {
  dispatch_threaded(pending, study.options.jobs, task, finished);
}

void dispatch_study(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                    const RunFinished& finished) {
  dispatch_threaded(pending, study.options.jobs, task, finished);
}

int serve_studies() { return 0; }

void end_studies(int) {}

}  // namespace usv
