#pragma once
// SIGINT, SIGTERM and SIGHUP (a closed terminal) during a run or a study. The first signal sets a
// flag: the study hands out no new run, lets the runs in flight finish and journal themselves, and
// stops with StudyInterrupted. A second signal ends the process at once: the runs in flight are
// discarded (never journaled) and --resume runs them again. The handler itself only removes the
// temporary files (unlink over a fixed table) and wakes a thread that does the rest outside the
// handler: it ends the child processes (plotting scripts), puts back what --force had moved aside
// when the replacement was not committed, and exits. A third signal ends the process at once
// whatever that thread is doing.
#include <signal.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace usv {

// What the first signal stops: a study (no new run; the runs in flight finish and are journaled)
// or a single run (it stops at its next step and writes nothing). The messages say which.
enum class InterruptScope { study, run };

// Installs the handlers for SIGINT, SIGTERM and SIGHUP (the study commands and run do, before any run).
// A second signal ends the process at once, removing the temporary files open then
// (remove_open_temporary_files, studies/storage/atomic_file.hpp).
void install_interrupt_handlers(InterruptScope scope = InterruptScope::study);

// For a process that outlives its studies (the Python module): installs the handlers for one
// call and puts back the ones it found when it ends, with the signal of that call forgotten, so
// the next call starts with none. A second signal during the call ends the process at once, as
// on the command line.
class ScopedInterruptHandlers {
 public:
  explicit ScopedInterruptHandlers(InterruptScope scope);
  ~ScopedInterruptHandlers();
  ScopedInterruptHandlers(const ScopedInterruptHandlers&) = delete;
  ScopedInterruptHandlers& operator=(const ScopedInterruptHandlers&) = delete;

 private:
  struct sigaction saved_interrupt_ {};  // the handlers found, put back at the end
  struct sigaction saved_terminate_ {};
  struct sigaction saved_hangup_ {};
};

bool interrupt_requested();
int interrupt_signal();  // the first signal received; 0 when none

// True once a second signal is ending the process: its temporary files are being removed, so a
// run in flight may fail for want of them; the journal records nothing from then on (the runs in
// flight are discarded, as the second signal says).
bool ending_at_once();

// Once a second signal is ending the process, a thread that would end it otherwise (main returning,
// an error reported) waits here instead, so that the ending thread alone decides what is left and
// with which status the process exits. Returns at once otherwise.
void wait_here_if_ending();

// A study's runs are all journaled: a signal from now on stops the writing of its tables or figures,
// which --resume does again, and the message of a second signal says so.
void note_study_runs_done();

// "SIGINT", "SIGTERM", "SIGHUP" or "a signal".
const char* signal_name(int signal);

// The shell's convention for a process ended by a signal: 128 + signal number (130 for
// SIGINT, 143 for SIGTERM, 129 for SIGHUP).
int interrupt_exit_status(int signal);

// Thrown by execute_study when a signal stopped it before every run was done. The runs
// that finished are in out_dir/journal; no study output (runs.csv, study.json, ...) is written.
class StudyInterrupted : public std::runtime_error {
 public:
  StudyInterrupted(int signal, std::string out_dir, std::size_t done, std::size_t total);
  int signal;
  std::string out_dir;
  std::size_t done, total;  // runs journaled (by earlier commands too) and runs of the study
};

}  // namespace usv
