#pragma once
// The writes of the tool's files into output folders (a file committed, a record rewritten, a run's
// folder made, a journal record), counted so that a process ending at once (a second signal) can
// close them: from then on none begins, and the thread that ends the process waits for those under
// way before it puts back what --force had moved aside, so that nothing is written behind it.
#include <chrono>
#include <string>

namespace usv {

// One write: throws IoError naming `what` when writes are closed.
class OutputWriteScope {
 public:
  explicit OutputWriteScope(const std::string& what);
  ~OutputWriteScope();
  OutputWriteScope(const OutputWriteScope&) = delete;
  OutputWriteScope& operator=(const OutputWriteScope&) = delete;
};

// No write begins from now on. Async-signal-safe (a lock-free flag).
void close_output_writes() noexcept;
bool output_writes_closed() noexcept;

// Waits until no write is under way (true), or `most` passes first (false).
bool drain_output_writes(std::chrono::milliseconds most);

}  // namespace usv
