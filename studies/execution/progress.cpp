#include "usvtrack/studies/execution/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <sstream>

namespace usv {

bool stderr_is_terminal() { return isatty(fileno(stderr)) != 0; }

bool progress_enabled(const ProgressMode& mode, std::size_t total) {
  if (mode.quiet || total <= 1) return false;
  return mode.forced || stderr_is_terminal();
}

ProgressLine::ProgressLine(std::string label, std::size_t total, bool enabled, std::ostream& out, bool terminal)
    : label_(std::move(label)), total_(total), enabled_(enabled), out_(out), terminal_(terminal),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

std::string ProgressLine::format(const std::string& label, std::size_t done, std::size_t total, std::size_t failed,
                                 double elapsed_s) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << label << ": " << done << "/" << total << " done, " << failed << " failed, " << elapsed_s << " s elapsed";
  if (done > 0 && done < total) {
    // Remaining runs at the mean rate so far.
    const double remaining = elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
    s << ", ~" << remaining << " s left";
  } else if (done == 0) {
    s << ", remaining unknown";
  }
  return s.str();
}

void ProgressLine::print_locked(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string text = format(label_, done_, total_, failed_, elapsed);
  if (terminal_) {
    out_ << "\r\033[K" << text;
    if (final_line) out_ << '\n';
  } else {
    out_ << text << '\n';
  }
  out_.flush();
  last_print_ = now;
}

void ProgressLine::run_finished(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  // A terminal line is cheap to rewrite; a log gets at most one line per second.
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if ((terminal_ && since >= 0.1) || since >= 1.0 || done_ == 1) print_locked(false);
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabled_) print_locked(true);
}

}  // namespace usv
