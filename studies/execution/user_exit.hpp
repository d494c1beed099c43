#pragma once
// When code a user brings ends the process from inside a call into it (core/user_code.hpp): exit()
// or quick_exit() in a plugin's law, abort(), a crash (SIGSEGV, SIGBUS, SIGFPE, SIGILL), or a
// Python controller calling the C library's exit. Without this the command ended with the user's
// status (exit(0): status 0 and no outputs, as if it had succeeded) and left its temporary files.
//
// Once watch_user_code_exits() has run, such an end is caught where the C library lets a program
// act: exit() runs its exit handlers (one of them may end the process with another status), and a
// fatal signal runs its handler. If the thread that ends the process is inside a call into user
// code, the handler
// - stops the journal (a run in flight on another thread is discarded, not journaled: --resume runs it);
// - removes every temporary file open (studies/storage/atomic_file.hpp) and the folder of the run
//   in flight when nothing else is in it, so no half-written run folder remains;
// - says on stderr which part (its plugin or Python class), which call, which run, and for a study
//   that its finished runs are journaled and --resume runs the others;
// - ends the process: exit() and quick_exit() with exit_user_code_ended (5), never the user's
//   status; a fatal signal by that same signal, as it would have without the handler.
// An exit outside user code (the program's own) is left alone. What no handler sees cannot be
// reported: _exit() or os._exit() (no exit handler runs), SIGKILL, an exit handler the user code
// registered itself and that ends the process first. A study stays resumable then too: its journal
// holds every finished run.
#include <string>

namespace usv {

// The exit status of a process that user code tried to end: neither success nor one of the
// statuses of a finished command.
inline constexpr int exit_user_code_ended = 5;

// Installs the handlers (once; later calls do nothing). The front ends call it once user code is
// registered: after loading plugins, when registering a Python controller. Installed late on
// purpose: exit handlers run last-registered first, so these run before the destructors of what
// the program built until then, which other threads may still be using.
void watch_user_code_exits();

// True once a handler is ending the process: the journal records nothing from then on.
bool user_code_is_ending_process();

// The run this thread executes, for the report: its label in a study ("3", "ftsmc") and its
// folder (empty: none). The innermost one on a thread counts; an inner one without a label keeps
// the outer one's.
class RunInProgress {
 public:
  RunInProgress(std::string folder, std::string label = "");
  ~RunInProgress();
  RunInProgress(const RunInProgress&) = delete;
  RunInProgress& operator=(const RunInProgress&) = delete;

  const std::string folder, label;
  const RunInProgress* const outer;

 private:
  int slot_;  // where the folder is listed for the handlers, or -1
};

// The study this process executes, for the report: its journal, which --resume continues.
class StudyInProgress {
 public:
  explicit StudyInProgress(std::string journal);
  ~StudyInProgress();
  StudyInProgress(const StudyInProgress&) = delete;
  StudyInProgress& operator=(const StudyInProgress&) = delete;

  const std::string journal;
  const StudyInProgress* const outer;
};

}  // namespace usv
