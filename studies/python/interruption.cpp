#include "interruption.hpp"

#include <csignal>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"

namespace py = pybind11;

namespace usv::python {


void throw_study_interrupted(const StudyInterrupted& e, const std::string& folder, bool owned) {
  const std::string name = signal_name(e.signal);
  if (owned)
    throw Interrupted(name + ": the study stopped after " + std::to_string(e.done) + " of " + std::to_string(e.total) +
                          " runs; it ran in a temporary folder, so nothing is kept (give out=DIR to keep an "
                          "interrupted study and resume it)",
                      e.signal, "", e.done, e.total, false);
  if (replacing_output_dir(folder)) {
    // No run was journaled, so the replacement is not committed: the previous output comes back.
    roll_back_output_dirs();
    throw Interrupted(name + ": the study stopped before its first run was journaled; nothing of it is kept, and the "
                          "previous output of '" + folder + "' is back",
                      e.signal, folder, 0, e.total, false);
  }
  if (!holds_study_journal(folder, false)) {
    roll_back_output_dirs();
    throw Interrupted(name + ": the study stopped before its first run; nothing was run or kept, so there is "
                          "nothing to resume: call it again to start it",
                      e.signal, folder, 0, e.total, false);
  }
  throw Interrupted(name + ": the study stopped after " + std::to_string(e.done) + " of " + std::to_string(e.total) +
                        " runs; the finished runs are kept in " + journal_path(folder) +
                        " (no tables are written for an unfinished study); to run the other " +
                        std::to_string(e.total - e.done) + ", call it again with out='" + folder +
                        "' and resume=True",
                    e.signal, folder, e.done, e.total, true);
}

void throw_run_interrupted(int signal, double t) {
  const std::vector<std::string> restored = roll_back_output_dirs();
  std::string back;
  for (const auto& folder : restored) back += "; the previous output of '" + folder + "' is back";
  throw Interrupted(std::string(signal_name(signal)) + ": the run stopped at t = " + format_real(t) +
                        " s; nothing was written (no summary.json, no timeseries.csv)" + back,
                    signal, "", 0, 1, false);
}

void bind_interrupted(py::module_& m) {
  // Never released: the type outlives the module's objects and must not be released after Python ends.
  static py::exception<Interrupted>* type = nullptr;
  type = new py::exception<Interrupted>(m, "Interrupted", PyExc_KeyboardInterrupt);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const Interrupted& e) {
      py::object error = py::handle(type->ptr())(e.what());
      error.attr("signal") = e.signal;
      error.attr("folder") = e.folder.empty() ? py::object(py::none()) : py::object(py::str(e.folder));
      error.attr("done") = e.done;
      error.attr("total") = e.total;
      error.attr("resumable") = e.resumable;
      PyErr_SetObject(type->ptr(), error.ptr());
    }
  });
}

}  // namespace usv::python
