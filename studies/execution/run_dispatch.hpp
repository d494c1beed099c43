#pragma once
// How the runs of a study reach the workers. execute_study decides which runs are to be done
// and what happens to each finished one; a dispatcher decides where they run. The threaded
// dispatcher runs them on --jobs threads of this process; another backend (processes of an
// MPI job) can take its place without the study knowing.
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

// The runs still to be done, in the order they are handed out: every run of a new study (held
// as a count, whatever the study's size), or the ones a resumed study's journal lacks.
class PendingRuns {
 public:
  static PendingRuns all(std::size_t runs) {
    PendingRuns p;
    p.count_ = runs;
    return p;
  }
  static PendingRuns listed(std::vector<std::size_t> indices) {
    PendingRuns p;
    p.count_ = indices.size();
    p.listed_ = std::move(indices);
    p.is_listed_ = true;
    return p;
  }
  std::size_t size() const { return count_; }
  std::size_t operator[](std::size_t k) const { return is_listed_ ? listed_[k] : k; }

 private:
  std::size_t count_ = 0;
  bool is_listed_ = false;
  std::vector<std::size_t> listed_;
};

// Runs one run (by its index in the study) and returns its result; must not throw.
using RunTask = std::function<StudyRunResult(std::size_t)>;
// Receives each finished run, one call at a time (never concurrently), in completion order.
using RunFinished = std::function<void(std::size_t, StudyRunResult&&)>;

// Runs every index of `pending` on min(jobs, pending.size()) threads (jobs = 0: all cores),
// taking the next index as a worker frees up, and hands each result to `finished`.
void dispatch_threaded(const PendingRuns& pending, unsigned jobs, const RunTask& task,
                       const RunFinished& finished);

}  // namespace usv
