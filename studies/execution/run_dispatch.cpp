#include "usvtrack/studies/execution/run_dispatch.hpp"

#include <mutex>

#include "usvtrack/studies/execution/parallel_for.hpp"

namespace usv {

void dispatch_threaded(const PendingRuns& pending, unsigned jobs, const RunTask& task,
                       const RunFinished& finished) {
  std::mutex finished_mutex;
  parallel_for(pending.size(), jobs, [&](std::size_t k) {
    StudyRunResult result = task(pending[k]);
    std::lock_guard<std::mutex> lock(finished_mutex);
    finished(pending[k], std::move(result));
  });
}

}  // namespace usv
