#pragma once
// Child processes that end with their command (the plotting scripts). A child is started without a
// shell, from an argument vector, in a process group of its own, with its output in a file, and
// waited for; SIGINT and SIGTERM keep reaching usvtrack meanwhile (std::system ignored SIGINT while
// it waited). While it runs its pid is kept where a signal handler can reach it, so that the signal
// path that ends the process at once (studies/execution/interrupt.cpp) ends it first, with what it
// started; and the child gets SIGKILL if usvtrack dies any other way (PR_SET_PDEATHSIG).
#include <string>
#include <vector>

namespace usv {

struct ChildResult {
  enum class Ended { exited, signalled, not_started };
  Ended ended = Ended::not_started;
  int status = -1;    // the exit status, when it exited
  int signal = 0;     // the signal that ended it, when signalled
  std::string error;  // why it did not start (no such program, an output that cannot be opened)
  bool ok() const { return ended == Ended::exited && status == 0; }
  // "exited with status 1", "ended by signal 9 (Killed)", "could not start: ..."
  std::string describe() const;
};

// Runs program with args (its argv[1...]) and waits for it. A program without '/' is looked for in
// PATH. stdin is /dev/null; stdout and stderr go to output_path (made or truncated; empty: /dev/null).
// Never throws for the child's sake: a program that cannot start is a result, not an exception.
ChildResult run_child_process(const std::string& program, const std::vector<std::string>& args,
                              const std::string& output_path);

// A path as an argument that no program reads as an option: "-dash" becomes "./-dash" (the same
// file); other paths are unchanged.
std::string path_argument(const std::string& path);

// Kills (SIGKILL, with the process group each leads) and reaps every child run_child_process is
// waiting for. Async-signal-safe: lock-free atomics, kill(2) and waitpid(2) only.
void end_child_processes() noexcept;

}  // namespace usv
