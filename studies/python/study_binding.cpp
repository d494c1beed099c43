// The study drivers from Python: run_sweep, run_compare and run_montecarlo, the code behind
// `usvtrack sweep`, `compare` and `montecarlo`, with the same grid and controller-list syntax and
// checks, journal, jobs, resumption and outputs (their tables byte for byte the command line's for
// any jobs). The GIL is released for the whole study: its runs go on the driver's threads, and only
// a controller written in Python takes the GIL, for its compute() calls.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "interruption.hpp"
#include "output_session.hpp"
#include "scenario_spec.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/reports/figures.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"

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

// How the study's folder is made ready: "owned" (a temporary folder the caller made for this study:
// used as it is), "fresh" (new or empty), "replace" (force=True) or "resume" (resume=True: the
// journal of an interrupted study is there, and only the runs it lacks are run).
struct StudyFolder {
  std::string path;
  bool owned = false;
  StudyFolderMode mode = StudyFolderMode::fresh;
};

StudyFolder study_folder(const std::string& path, const std::string& word) {
  if (word == "owned") return {path, true, StudyFolderMode::fresh};
  if (word == "fresh") return {path, false, StudyFolderMode::fresh};
  if (word == "replace") return {path, false, StudyFolderMode::replace};
  if (word == "resume") return {path, false, StudyFolderMode::resume};
  throw ConfigError("folder mode '" + word + "'; allowed: owned, fresh, replace, resume");
}

// Runs a driver with the GIL released, as one command (output_session.hpp), with the study's signal
// handling installed for the call; an interruption becomes usvtrack.Interrupted (interruption.hpp).
template <class Driver>
auto run_study(const StudyFolder& folder, StudyOptions& options, Driver&& driver) {
  options.resume = folder.mode == StudyFolderMode::resume;
  py::gil_scoped_release release;
  return in_output_session([&] {
    if (!folder.owned)
      prepare_study_folder(folder.path, folder.mode, false, StudyFolderWords{"force=True", "resume=True", "out"});
    ScopedInterruptHandlers handlers(InterruptScope::study);
    try {
      return driver();
    } catch (const StudyInterrupted& e) {
      throw_study_interrupted(e, folder.path, folder.owned);
    }
  });
}

py::dict tally_dict(std::size_t runs, std::size_t failed) {
  py::dict out;
  out["runs"] = runs;
  out["failed"] = failed;
  return out;
}

// grids: "KEY=VALUES" items as `--grid` takes them.
py::dict sweep(const ScenarioSpec& spec, const std::vector<std::string>& grids, const std::string& path,
               const std::string& mode, int jobs, bool quiet) {
  SweepRequest request;
  request.config = spec.config_path;
  request.overrides = spec.overrides;
  request.axes = parse_grids(grids, scenario_schema());
  for (const auto& axis : request.axes)
    if (const std::string* item = find_override(request.overrides, axis.key))
      throw ConfigError("command line: config key '" + axis.key + "' is given by --grid and by '--set " + *item +
                        "'; allowed: one of them");
  request.out_dir = path;
  request.options = study_options("sweep", jobs, quiet);
  const StudyTally tally = run_study(study_folder(path, mode), request.options, [&] { return run_sweep(request); });
  return tally_dict(tally.runs, tally.failed);
}

// controllers: entries as `--controllers` lists them, NAME or NAME[key=value,...].
py::dict compare(const ScenarioSpec& spec, const std::vector<std::string>& controllers, const std::string& path,
                 const std::string& mode, int jobs, bool quiet) {
  CompareRequest request;
  request.config = spec.config_path;
  request.overrides = spec.overrides;
  if (const std::string* item = find_override(request.overrides, "controller.name"))
    throw ConfigError("command line: '--set " + *item +
                      "' would be replaced by each controller of the comparison; allowed: --controllers a,b,c");
  request.controllers = controllers;
  request.out_dir = path;
  request.options = study_options("compare", jobs, quiet);
  check_controller_list(request.controllers);
  const StudyOutcome outcome =
      run_study(study_folder(path, mode), request.options, [&] { return run_compare(request); });
  return tally_dict(outcome.results.size(), count_failed(outcome.results));
}

// seeds realizations first_seed, first_seed + 1, ... of the seed key (empty: <disturbance.type>.seed).
py::dict montecarlo(const ScenarioSpec& spec, long seeds, long first_seed, const std::string& seed_key,
                    const std::string& path, const std::string& mode, int jobs, bool quiet) {
  MonteCarloRequest request;
  request.config = spec.config_path;
  request.overrides = spec.overrides;
  request.seed_key = seed_key;
  request.seeds = seeds;
  request.first_seed = first_seed;
  request.out_dir = path;
  request.options = study_options("montecarlo", jobs, quiet);
  if (request.seeds < 1) throw ConfigError("seeds = " + std::to_string(seeds) + ": the number of realizations must be at least 1");
  resolve_seed_key(request);
  const StudyTally tally = run_study(study_folder(path, mode), request.options, [&] { return run_montecarlo(request); });
  return tally_dict(tally.runs, tally.failed);
}

// The figures of a study or run folder, drawn by scripts/plot.py (or script) as the commands draw
// them. Returns None when drawn, else why not (no Python with matplotlib); a script that ran and
// failed raises.
py::object draw_figures(const std::string& folder, const std::string& script) {
  PlotResult plotted;
  {
    py::gil_scoped_release release;
    const PlottingTool tool = find_plotting_tool(script.empty() ? data_file("scripts/plot.py") : script);
    if (!tool.available) {
      py::gil_scoped_acquire gil;
      return py::str(tool.reason);
    }
    plotted = plot_folder(tool, folder);
  }
  if (!plotted.ok) throw IoError("figures of " + folder + ": " + plotted.message);
  return py::none();
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("run_sweep", &sweep, py::arg("scenario"), py::arg("grids"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a sweep as `usvtrack sweep` into folder; usvtrack.sweep() wraps it.");
  m.def("run_compare", &compare, py::arg("scenario"), py::arg("controllers"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a comparison as `usvtrack compare` into folder; usvtrack.compare() wraps it.");
  m.def("run_montecarlo", &montecarlo, py::arg("scenario"), py::arg("seeds"), py::arg("first_seed"),
        py::arg("seed_key"), py::arg("folder"), py::arg("mode"), py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a Monte Carlo study as `usvtrack montecarlo` into folder; usvtrack.montecarlo() wraps it.");
  m.def("draw_figures", &draw_figures, py::arg("folder"), py::arg("script") = "",
        "Draws the figures of a folder with scripts/plot.py; usvtrack.draw_figures() wraps it.");
}

}  // namespace usv::python
