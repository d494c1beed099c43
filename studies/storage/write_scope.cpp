#include "usvtrack/studies/storage/write_scope.hpp"

#include <atomic>
#include <thread>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

// Sequentially consistent: a write that counted itself before the flag was set is seen by the
// drain, and one that counts itself after sees the flag and backs out.
std::atomic<bool> closed{false};
std::atomic<long> under_way{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<long>::is_always_lock_free);

}  // namespace

OutputWriteScope::OutputWriteScope(const std::string& what) {
  under_way.fetch_add(1);
  if (closed.load()) {
    under_way.fetch_sub(1);
    throw IoError("'" + printable(what, 400) + "' is not written: the process is ending");
  }
}

OutputWriteScope::~OutputWriteScope() { under_way.fetch_sub(1); }

void close_output_writes() noexcept { closed.store(true); }

bool output_writes_closed() noexcept { return closed.load(); }

bool drain_output_writes(std::chrono::milliseconds most) {
  const auto give_up = std::chrono::steady_clock::now() + most;
  while (under_way.load() > 0) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace usv
