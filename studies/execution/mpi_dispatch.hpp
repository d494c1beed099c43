#pragma once
// The runs of a study across the processes of an MPI job (`mpirun -n N usvtrack sweep ...`).
// Rank 0 runs the command: it announces each study to the other ranks, hands out run indices
// as threads ask for them (runs differ in cost, so nothing is split in advance), runs some on
// its own threads and calls `finished` for every result, so runs.csv, study.json, the journal
// and the progress line are written by rank 0 alone. The other ranks build the same runs from
// the announced study and run the indices they are handed on --jobs threads, each thread
// asking for its own; a run writes its own folder (runs/NNN/) wherever it ran, so the output
// directory must be on a filesystem every rank sees. Results travel bit-exact
// (study_messages.hpp): the outputs are the same as with dispatch_threaded.
#include <cstddef>
#include <vector>

#include "usvtrack/studies/execution/run_dispatch.hpp"
#include "usvtrack/studies/execution/messages.hpp"

namespace usv {

// On rank 0: announces `study`, runs `pending` across the job and returns when every result
// went through `finished`. On another rank (called from execute_study inside serve_studies):
// runs what rank 0 hands out with `task`; `pending` and `finished` are not used there. An
// exception thrown by `finished` stops the handing out; the runs already handed out finish,
// then it is rethrown.
void dispatch_mpi(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                  const RunFinished& finished);

// What execute_study calls: dispatch_mpi inside an MPI job of more than one process, else
// dispatch_threaded.
void dispatch_study(const StudyPlan& study, const PendingRuns& pending, const RunTask& task,
                    const RunFinished& finished);

// On a rank other than 0: takes part in every study rank 0 announces, until rank 0 ends the
// job; returns rank 0's exit status.
int serve_studies();

// On rank 0: ends the job for the other ranks, which exit with `status`.
void end_studies(int status);

}  // namespace usv
