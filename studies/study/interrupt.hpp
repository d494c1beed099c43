#pragma once
// SIGINT and SIGTERM during a study. The first signal sets a flag (nothing else is safe in a
// signal handler): the study hands out no new run, lets the runs in flight finish and
// journal themselves, and stops with StudyInterrupted. A second signal ends the process at
// once: the runs in flight are discarded (never journaled) and --resume runs them again.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace usv {

// Installs the handlers for SIGINT and SIGTERM (the study commands do, before any run).
void install_interrupt_handlers();

bool interrupt_requested();
int interrupt_signal();  // the first signal received; 0 when none

// The shell's convention for a process ended by a signal: 128 + signal number (130 for
// SIGINT, 143 for SIGTERM).
int interrupt_exit_status(int signal);

// Thrown by execute_study when a signal stopped it before every run was done. The runs
// that finished are in out_dir/journal; no study output (runs.csv, study.json, ...) is written.
class StudyInterrupted : public std::runtime_error {
 public:
  StudyInterrupted(int signal, std::string out_dir, std::size_t done, std::size_t total);
  int signal;
  std::string out_dir;
  std::size_t done, total;  // runs journaled (from earlier sessions too) and runs of the study
};

}  // namespace usv
