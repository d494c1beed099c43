#include "studies/study/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace usv {

namespace {

// Lock-free atomics are the only shared state a signal handler may touch ([support.signal]).
std::atomic<int> first_signal{0};  // 0 until a signal arrives
static_assert(std::atomic<int>::is_always_lock_free);

void say(const char* text) {
  // write(2) is async-signal-safe; a short write to stderr is not worth retrying here.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
}

extern "C" void on_interrupt(int signal) {
  int none = 0;
  if (first_signal.compare_exchange_strong(none, signal)) {
    say("\nusvtrack: stopping: no new runs; the runs in flight finish first (signal again to discard them)\n");
    return;
  }
  say("\nusvtrack: stopped at once; the runs in flight are discarded. Run the same command with --resume "
      "to continue the study.\n");
  ::_exit(128 + signal);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // the workers' file writes go on undisturbed
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return first_signal.load() != 0; }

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
