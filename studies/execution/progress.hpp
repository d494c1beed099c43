#pragma once
// The progress line of a study on stderr: done/total, failed, elapsed, estimated remaining.
// On a terminal it rewrites one line; elsewhere (when asked for) it prints a line at most
// once per second and at the end.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace usv {

struct ProgressMode {
  bool quiet = false;   // --quiet: never
  bool forced = false;  // --progress: also when stderr is not a terminal
};

// Whether a study of `total` runs shows progress under this mode (only studies of more
// than one run do).
bool progress_enabled(const ProgressMode& mode, std::size_t total);

class ProgressLine {
 public:
  ProgressLine(std::string label, std::size_t total, bool enabled, std::ostream& out, bool terminal);

  void run_finished(bool failed);  // thread-safe
  void finish();                   // prints the final state and ends the line

  // "label: 37/100 done, 1 failed, 12.3 s elapsed, ~20.9 s left"
  static std::string format(const std::string& label, std::size_t done, std::size_t total, std::size_t failed,
                            double elapsed_s);

 private:
  void print_locked(bool final_line);

  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::ostream& out_;
  bool terminal_;
  std::size_t done_ = 0, failed_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
  std::mutex mutex_;
};

bool stderr_is_terminal();

}  // namespace usv
