#pragma once
// Ctrl-C (SIGINT) or SIGTERM during a run or a study called from Python. For the call the
// framework's own handlers are installed (ScopedInterruptHandlers, studies/execution/interrupt.hpp):
// a study hands out no new run and lets the runs in flight finish and journal themselves; a run
// stops at its next step and writes nothing. Python then gets usvtrack.Interrupted, a
// KeyboardInterrupt, which says what is kept and how to resume; Python's handlers are back.
#include <cstddef>
#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>

#include "usvtrack/studies/execution/interrupt.hpp"

namespace usv::python {

// What usvtrack.Interrupted carries: the message, the signal, and for a study its folder and the
// runs journaled of all (a run: no folder, 0 of 1).
struct Interrupted : std::runtime_error {
  Interrupted(const std::string& message, int signal, std::string folder, std::size_t done, std::size_t total,
              bool resumable)
      : std::runtime_error(message), signal(signal), folder(std::move(folder)), done(done), total(total),
        resumable(resumable) {}
  int signal;
  std::string folder;
  std::size_t done, total;
  bool resumable;  // the folder holds the journal that resume=True continues
};

// The study stopped by a signal, as the command line reports it (report_interruption): what is
// kept, or, stopped before its first run was journaled, that nothing was kept (the folders it made
// are removed, what force=True had moved aside is put back). A temporary folder (owned) is gone
// with the call, so nothing is resumable from it.
[[noreturn]] void throw_study_interrupted(const StudyInterrupted& e, const std::string& folder, bool owned);

// A run stopped at its next step by a signal at time t: nothing was written.
[[noreturn]] void throw_run_interrupted(int signal, double t);

void bind_interrupted(pybind11::module_& m);  // usvtrack.Interrupted

}  // namespace usv::python
