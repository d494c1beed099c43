// The study drivers from Python: run_sweep and run_compare, the code behind `usvtrack sweep` and
// `usvtrack compare`, with the same grid and controller-list syntax and checks, journal, jobs and
// outputs (runs.csv and metrics.csv byte for byte the command line's for any jobs). The GIL is released for the whole study: its runs go on the driver's threads, and only a
// controller written in Python takes the GIL, for its compute() calls.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "scenario_spec.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

// The options of a study as `--jobs N [--quiet]` gives them.
StudyOptions study_options(const std::string& label, int jobs, bool quiet) {
  if (jobs < 0 || jobs > 4096) throw ConfigError("jobs = " + std::to_string(jobs) + ": allowed 0 (every core) to 4096");
  StudyOptions options;
  options.jobs = static_cast<unsigned>(jobs);
  options.progress.quiet = quiet;
  options.label = label;
  return options;
}

// grids: "KEY=VALUES" items as `--grid` takes them; folder_mode: owned, fresh or replace (run_binding.cpp).
py::dict sweep(const ScenarioSpec& spec, const std::vector<std::string>& grids, const std::string& folder,
               const std::string& folder_mode, int jobs, bool quiet) {
  SweepRequest request;
  request.config = spec.config_path;
  request.overrides = spec.overrides;
  request.axes = parse_grids(grids, scenario_schema());
  for (const auto& axis : request.axes)
    if (const std::string* item = find_override(request.overrides, axis.key))
      throw ConfigError("command line: config key '" + axis.key + "' is given by --grid and by '--set " + *item +
                        "'; allowed: one of them");
  request.out_dir = folder;
  request.options = study_options("sweep", jobs, quiet);
  StudyTally tally;
  {
    py::gil_scoped_release release;
    if (folder_mode != "owned") prepare_output_dir(folder, folder_mode == "replace");
    tally = run_sweep(request);
  }
  py::dict out;
  out["runs"] = tally.runs;
  out["failed"] = tally.failed;
  return out;
}

// controllers: entries as `--controllers` lists them, NAME or NAME[key=value,...].
py::dict compare(const ScenarioSpec& spec, const std::vector<std::string>& controllers, const std::string& folder,
                 const std::string& folder_mode, int jobs, bool quiet) {
  CompareRequest request;
  request.config = spec.config_path;
  request.overrides = spec.overrides;
  if (const std::string* item = find_override(request.overrides, "controller.name"))
    throw ConfigError("command line: '--set " + *item +
                      "' would be replaced by each controller of the comparison; allowed: --controllers a,b,c");
  request.controllers = controllers;
  request.out_dir = folder;
  request.options = study_options("compare", jobs, quiet);
  check_controller_list(request.controllers);
  StudyOutcome outcome;
  {
    py::gil_scoped_release release;
    if (folder_mode != "owned") prepare_output_dir(folder, folder_mode == "replace");
    outcome = run_compare(request);
  }
  py::dict out;
  out["runs"] = outcome.results.size();
  out["failed"] = count_failed(outcome.results);
  return out;
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("run_sweep", &sweep, py::arg("scenario"), py::arg("grids"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a sweep as `usvtrack sweep` into folder; usvtrack.sweep() wraps it.");
  m.def("run_compare", &compare, py::arg("scenario"), py::arg("controllers"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a comparison as `usvtrack compare` into folder; usvtrack.compare() wraps it.");
}

}  // namespace usv::python
