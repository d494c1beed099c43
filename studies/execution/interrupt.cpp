#include "usvtrack/studies/execution/interrupt.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "usvtrack/studies/execution/child_process.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"

namespace usv {

namespace {

// Lock-free atomics are the only shared state a signal handler may touch ([support.signal]).
std::atomic<int> first_signal{0};  // 0 until a signal arrives
static_assert(std::atomic<int>::is_always_lock_free);

void say(const char* text) {
  // write(2) is async-signal-safe; a short write to stderr is not worth retrying here.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
}

std::atomic<int> scope_of_handlers{static_cast<int>(InterruptScope::study)};
std::atomic<bool> ending{false};
std::atomic<int> wake_fd{-1};
std::atomic<bool> runs_done{false};  // a study's runs are all done (journaled): only its outputs remain  // the write end of the pipe the ending thread waits on
static_assert(std::atomic<bool>::is_always_lock_free);

// The second signal's work, outside the handler: the children go, what --force moved aside and was
// not committed comes back, and the process exits with the signal's status.
[[noreturn]] void end_at_once(int signal) {
  const bool run = scope_of_handlers.load() == static_cast<int>(InterruptScope::run);
  // The writes under way finish first (none begins now): nothing is written behind the roll-back.
  drain_output_writes(std::chrono::seconds(10));
  roll_back_output_dirs();
  const std::vector<std::string> restored = output_dirs_put_back();  // now, or by the first signal's stop
  std::string text = run ? "\nusvtrack: stopped at once; nothing was written"
                     : runs_done.load()
                         ? "\nusvtrack: stopped at once after the study's runs had finished; its tables may be missing "
                           "or its figures not drawn: the same command with --resume writes them again"
                     : restored.empty() ? "\nusvtrack: stopped at once; the runs in flight are discarded. Run the same "
                                          "command with --resume to continue the study"
                                        : "\nusvtrack: stopped at once, before the study's first run was journaled; "
                                          "nothing of it is kept";
  for (const auto& folder : restored) text += "; the previous output of '" + folder + "' is back";
  text += ".\n";
  say(text.c_str());
  std::_Exit(128 + signal);
}

void wait_for_second_signal(int read_fd) {
  int signal = 0;
  for (;;) {
    const ssize_t n = ::read(read_fd, &signal, sizeof signal);
    if (n == static_cast<ssize_t>(sizeof signal)) end_at_once(signal);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
  }
}

// Started once per process, before the first handler is installed.
void start_ending_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;  // then the handler ends the process itself
    std::thread(wait_for_second_signal, fds[0]).detach();
    wake_fd.store(fds[1]);
  });
}

extern "C" void on_interrupt(int signal) {
  const bool run = scope_of_handlers.load() == static_cast<int>(InterruptScope::run);
  int none = 0;
  if (first_signal.compare_exchange_strong(none, signal)) {
    say(run ? "\nusvtrack: stopping the run at its next step; it writes nothing (signal again to end at once)\n"
            : "\nusvtrack: stopping: no new runs; the runs in flight finish first (signal again to discard them)\n");
    return;
  }
  // A plotting script must not write on after the lock goes with this process.
  end_child_processes();
  if (ending.exchange(true)) ::_exit(128 + signal);  // a third signal: at once, whatever is under way
  // Before the files go: a run that then fails for want of them is not journaled.
  remove_open_temporary_files();
  const int fd = wake_fd.load();
  if (fd >= 0 && ::write(fd, &signal, sizeof signal) == static_cast<ssize_t>(sizeof signal)) return;
  say(run ? "\nusvtrack: stopped at once; nothing was written.\n"
          : "\nusvtrack: stopped at once; the runs in flight are discarded. Run the same command with --resume "
            "to continue the study.\n");
  ::_exit(128 + signal);
}

void install(InterruptScope scope, struct sigaction* saved_interrupt, struct sigaction* saved_terminate,
             struct sigaction* saved_hangup) {
  start_ending_thread();
  scope_of_handlers.store(static_cast<int>(scope));
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // the workers' file writes go on undisturbed
  sigaction(SIGINT, &action, saved_interrupt);
  sigaction(SIGTERM, &action, saved_terminate);
  sigaction(SIGHUP, &action, saved_hangup);
}

}  // namespace

void install_interrupt_handlers(InterruptScope scope) { install(scope, nullptr, nullptr, nullptr); }

ScopedInterruptHandlers::ScopedInterruptHandlers(InterruptScope scope) {
  first_signal.store(0);
  install(scope, &saved_interrupt_, &saved_terminate_, &saved_hangup_);
}

ScopedInterruptHandlers::~ScopedInterruptHandlers() {
  sigaction(SIGINT, &saved_interrupt_, nullptr);
  sigaction(SIGTERM, &saved_terminate_, nullptr);
  sigaction(SIGHUP, &saved_hangup_, nullptr);
  first_signal.store(0);
}

void note_study_runs_done() { runs_done.store(true); }

void wait_here_if_ending() {
  if (!ending.load()) return;
  for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // the ending thread exits the process
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

bool interrupt_requested() { return first_signal.load() != 0; }

bool ending_at_once() { return ending.load(); }

int interrupt_signal() { return first_signal.load(); }

int interrupt_exit_status(int signal) { return 128 + signal; }

StudyInterrupted::StudyInterrupted(int signal_, std::string out_dir_, std::size_t done_, std::size_t total_)
    : std::runtime_error("the study in " + out_dir_ + " was interrupted after " + std::to_string(done_) + " of " +
                         std::to_string(total_) + " runs"),
      signal(signal_),
      out_dir(std::move(out_dir_)),
      done(done_),
      total(total_) {}

}  // namespace usv
