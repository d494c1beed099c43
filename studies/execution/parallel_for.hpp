#pragma once
// Runs n independent tasks on a fixed number of worker threads. Workers take the next index
// from a shared atomic counter, so long and short tasks balance themselves; the caller keeps
// results indexed by task, which makes the output independent of the number of workers.
#include <cstddef>
#include <functional>

namespace usv {

// The number of workers for a --jobs value: 0 means every hardware thread (at least 1).
unsigned resolve_jobs(unsigned requested);

// Calls task(i) for every i in [0, n) on min(jobs, n) threads (jobs = 0: all cores) and
// returns when all are done. A task that throws stops no other task; the first exception
// (lowest index) is rethrown after every worker has joined.
void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& task);

}  // namespace usv
