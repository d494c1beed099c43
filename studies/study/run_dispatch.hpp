#pragma once
// How the runs of a study reach the workers. execute_study decides which runs are to be done
// and what happens to each finished one; a dispatcher decides where they run. The threaded
// dispatcher runs them on --jobs threads of this process; another backend (processes of an
// MPI job) can take its place without the study knowing.
#include <cstddef>
#include <functional>
#include <vector>

#include "studies/study/study_runner.hpp"

namespace usv {

// Runs one run (by its index in the study) and returns its result; must not throw.
using RunTask = std::function<StudyRunResult(std::size_t)>;
// Receives each finished run, one call at a time (never concurrently), in completion order.
using RunFinished = std::function<void(std::size_t, StudyRunResult&&)>;

// Runs every index of `pending` on min(jobs, pending.size()) threads (jobs = 0: all cores),
// taking the next index as a worker frees up, and hands each result to `finished`.
void dispatch_threaded(const std::vector<std::size_t>& pending, unsigned jobs, const RunTask& task,
                       const RunFinished& finished);

}  // namespace usv
