#pragma once
// The MPI job a study command runs in. A session joins the job (MPI_Init) only when the process
// was started by an MPI launcher with more than one process, so a plain `usvtrack sweep` never
// touches MPI; it leaves the job (MPI_Finalize) when it ends. Without a session, or in a build
// without MPI (USVTRACK_MPI off), the process is rank 0 of a job of one.
namespace usv {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  static int rank();  // 0 outside a job
  static int size();  // 1 outside a job
  static bool is_root() { return rank() == 0; }
  // Processes of the job on this machine (they share its cores); 1 outside a job.
  static int ranks_on_this_node();
  // Whether every thread may call MPI (MPI_THREAD_MULTIPLE was granted); else only one
  // thread of a worker rank talks to rank 0.
  static bool threads_may_communicate();
};

// Worker threads of this process for --jobs: `jobs` itself, or with 0 this machine's cores
// shared among the job's processes on it (at least one).
unsigned threads_per_rank(unsigned jobs);

}  // namespace usv
