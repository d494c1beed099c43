#include "usvtrack/studies/execution/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

#include "usvtrack/studies/execution/child_process.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"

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
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt(int signal) {
  const bool run = scope_of_handlers.load() == static_cast<int>(InterruptScope::run);
  int none = 0;
  if (first_signal.compare_exchange_strong(none, signal)) {
    say(run ? "\nusvtrack: stopping the run at its next step; it writes nothing (signal again to end at once)\n"
            : "\nusvtrack: stopping: no new runs; the runs in flight finish first (signal again to discard them)\n");
    return;
  }
  ending.store(true);  // before the files go: a run that then fails for want of them is not journaled
  end_child_processes();  // a plotting script must not write on after the lock goes with this process
  remove_open_temporary_files();
  say(run ? "\nusvtrack: stopped at once; nothing was written.\n"
          : "\nusvtrack: stopped at once; the runs in flight are discarded. Run the same command with --resume "
            "to continue the study.\n");
  ::_exit(128 + signal);
}

}  // namespace

namespace {

void install(InterruptScope scope, struct sigaction* saved_interrupt, struct sigaction* saved_terminate) {
  scope_of_handlers.store(static_cast<int>(scope));
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // the workers' file writes go on undisturbed
  sigaction(SIGINT, &action, saved_interrupt);
  sigaction(SIGTERM, &action, saved_terminate);
}

}  // namespace

void install_interrupt_handlers(InterruptScope scope) { install(scope, nullptr, nullptr); }

ScopedInterruptHandlers::ScopedInterruptHandlers(InterruptScope scope) {
  first_signal.store(0);
  install(scope, &saved_interrupt_, &saved_terminate_);
}

ScopedInterruptHandlers::~ScopedInterruptHandlers() {
  sigaction(SIGINT, &saved_interrupt_, nullptr);
  sigaction(SIGTERM, &saved_terminate_, nullptr);
  first_signal.store(0);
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
