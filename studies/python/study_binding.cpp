// The study drivers from Python: run_sweep, run_compare, run_montecarlo and run_ensemble, the code
// behind `usvtrack sweep`, `compare`, `montecarlo` and `ensemble`: the same plan functions (studies/drivers/
// study_plans.hpp, with the Python keywords in their messages) over the config the Scenario read,
// and the same tables, journal, jobs, resumption and outputs (their tables byte for byte the command line's for
// any jobs). The GIL is released for the whole study: its runs go on the driver's threads, and only
// a controller written in Python takes the GIL, for its compute() calls.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>
#include <type_traits>
#include <vector>

#include "interruption.hpp"
#include "output_session.hpp"
#include "scenario_spec.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/reports/figures.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

// The study's folder and how it is made ready (output_session.hpp).
struct StudyFolder {
  std::string path;
  bool owned = false;
  StudyFolderMode mode = StudyFolderMode::fresh;
};

StudyFolder study_folder(const std::string& path, const std::string& word) {
  switch (folder_mode_named(word, true)) {
    case FolderMode::owned: return {path, true, StudyFolderMode::fresh};
    case FolderMode::fresh: return {path, false, StudyFolderMode::fresh};
    case FolderMode::replace: return {path, false, StudyFolderMode::replace};
    case FolderMode::resume: break;
  }
  return {path, false, StudyFolderMode::resume};
}

// Runs the plan into its kind's tables with the GIL released, as one command (output_session.hpp),
// with the study's signal handling installed for the call; an interruption becomes
// usvtrack.Interrupted (interruption.hpp).
StudyTally run_study(const StudyFolder& folder, const StudyPlan& plan) {
  py::gil_scoped_release release;
  return in_output_session([&] {
    ScopedInterruptHandlers handlers(InterruptScope::study);  // before the folder, as on the command line
    try {
      if (!folder.owned)
        prepare_study_folder(folder.path, folder.mode, false, python_folder_words("out"));
      return run_planned_study(plan);
    } catch (const StudyInterrupted& e) {
      throw_study_interrupted(e, folder.path, folder.owned);
    }
  });
}

py::dict tally_dict(const StudyTally& tally) {
  py::dict out;
  out["runs"] = tally.runs;
  out["failed"] = tally.failed;
  return out;
}

// What every study of a Scenario is given: its config as the Scenario read it, its overrides,
// the folder and the options as `--jobs N [--quiet]` (and --resume) give them.
template <class Request>
Request study_request(const ScenarioSpec& spec, const std::string& label, const StudyFolder& folder, int jobs,
                      bool quiet) {
  Request request;
  request.source = spec.source;
  request.overrides = spec.overrides;
  request.out_dir = folder.path;
  request.options.jobs = study_jobs(jobs, "jobs =");
  request.options.progress.quiet = quiet;
  request.options.label = label;
  request.options.resume = folder.mode == StudyFolderMode::resume;
  return request;
}

// grids: "KEY=VALUES" items as `--grid` takes them.
py::dict sweep(const ScenarioSpec& spec, const std::vector<std::string>& grids, const std::string& path,
               const std::string& mode, int jobs, bool quiet) {
  const StudyFolder folder = study_folder(path, mode);
  auto request = study_request<SweepRequest>(spec, "sweep", folder, jobs, quiet);
  request.grids = grids;
  return tally_dict(run_study(folder, plan_sweep(request, python_plan_words())));
}

// controllers: entries as `--controllers` lists them, NAME or NAME[key=value,...].
py::dict compare(const ScenarioSpec& spec, const std::vector<std::string>& controllers, const std::string& path,
                 const std::string& mode, int jobs, bool quiet) {
  const StudyFolder folder = study_folder(path, mode);
  auto request = study_request<CompareRequest>(spec, "compare", folder, jobs, quiet);
  request.controllers = controllers;
  return tally_dict(run_study(folder, plan_compare(request, python_plan_words())));
}

// seeds realizations first_seed, first_seed + 1, ... of the seed key (empty: <disturbance.type>.seed).
py::dict montecarlo(const ScenarioSpec& spec, long seeds, long first_seed, const std::string& seed_key,
                    const std::string& path, const std::string& mode, int jobs, bool quiet) {
  const StudyFolder folder = study_folder(path, mode);
  auto request = study_request<MonteCarloRequest>(spec, "montecarlo", folder, jobs, quiet);
  request.seeds = seeds;
  request.first_seed = first_seed;
  request.seed_key = seed_key;
  return tally_dict(run_study(folder, plan_montecarlo(request, python_plan_words())));
}

// members drawing the keys of vary ("KEY ~ DISTRIBUTION") by design from seed, for the scenario's
// controller or, as a paired comparison, for each of controllers, whose claims are judged.
py::dict ensemble(const ScenarioSpec& spec, long members, const std::vector<std::string>& vary, const std::string& design,
                  long seed, const std::vector<std::string>& controllers, const std::vector<std::string>& claims,
                  const std::string& path, const std::string& mode, int jobs, bool quiet) {
  const StudyFolder folder = study_folder(path, mode);
  auto request = study_request<EnsembleRequest>(spec, "ensemble", folder, jobs, quiet);
  request.members = members;
  request.vary = vary;
  request.design = design;
  request.seed = seed;
  request.controllers = controllers;
  request.claims = claims;
  return tally_dict(run_study(folder, plan_ensemble(request, python_plan_words())));
}

// The figures of a study or run folder, drawn by scripts/plot.py (or script) as the commands draw
// them. Returns None when drawn, else why not (no Python with matplotlib); a script that ran and
// failed raises.
py::object draw_figures(const std::string& folder, const std::string& script) {
  PlottingTool tool;
  PlotResult plotted;
  {
    py::gil_scoped_release release;  // both start a Python process of their own
    in_output_session([&] {
      // The figures read a finished folder and are written into it: locked meanwhile, as a command's.
      open_finished_folder(folder, python_folder_words("folder"), false);
      prepare_output_dir(folder, OutputMode::resume);
      tool = find_plotting_tool(script.empty() ? data_file("scripts/plot.py") : script);
      if (tool.available) plotted = plot_folder(tool, folder);
      return 0;
    });
  }
  if (!tool.available) return py::str(tool.reason);
  if (!plotted.ok) throw IoError("figures of " + folder + ": " + plotted.message);
  return py::none();
}

// A folder of finished output opened for reading (studies/storage/finished_folder.hpp): its kind,
// or ConfigError saying why it cannot be read yet (another process writes it, a study in it did
// not finish). The Python side reads a study's tables only after this.
py::dict open_folder(const std::string& folder) {
  FinishedFolder opened;
  {
    py::gil_scoped_release release;
    opened = open_finished_folder(folder, python_folder_words("folder"), false);
  }
  py::dict out;
  out["kind"] = finished_kind_name(opened.kind);
  out["study_kind"] = opened.study_kind;
  return out;
}

// The columns of a study's tables that hold integers: the row numbers ("index", an ensemble's
// "member") and each field of a run's result whose type is an integer (result_fields.hpp).
std::vector<std::string> integer_columns() {
  std::vector<std::string> names{"index", "member"};
  StudyRunResult result;
  visit_study_run_result(result, [&](const FieldInfo& field, auto& value) {
    for_each_column(field, value, [&](const Column& column, auto& scalar) {
      using T = std::remove_cv_t<std::remove_reference_t<decltype(scalar)>>;
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) names.push_back(column.name());
    });
  });
  return names;
}

}  // namespace

void bind_studies(py::module_& m) {
  m.def("_integer_columns", &integer_columns, "The columns of a study's tables that hold integers.");
  m.def("run_sweep", &sweep, py::arg("scenario"), py::arg("grids"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a sweep as `usvtrack sweep` into folder; usvtrack.sweep() wraps it.");
  m.def("run_compare", &compare, py::arg("scenario"), py::arg("controllers"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a comparison as `usvtrack compare` into folder; usvtrack.compare() wraps it.");
  m.def("run_montecarlo", &montecarlo, py::arg("scenario"), py::arg("seeds"), py::arg("first_seed"),
        py::arg("seed_key"), py::arg("folder"), py::arg("mode"), py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs a Monte Carlo study as `usvtrack montecarlo` into folder; usvtrack.montecarlo() wraps it.");
  m.def("run_ensemble", &ensemble, py::arg("scenario"), py::arg("members"), py::arg("vary"), py::arg("design"),
        py::arg("seed"), py::arg("controllers"), py::arg("claims"), py::arg("folder"), py::arg("mode"),
        py::arg("jobs") = 0, py::arg("quiet") = true,
        "Runs an ensemble as `usvtrack ensemble` into folder; usvtrack.ensemble() wraps it.");
  m.def("open_finished_folder", &open_folder, py::arg("folder"),
        "Checks that a folder is finished and not being written (else ConfigError says why); returns its kind.");
  m.def("draw_figures", &draw_figures, py::arg("folder"), py::arg("script") = "",
        "Draws the figures of a folder with scripts/plot.py; usvtrack.draw_figures() wraps it.");
}

}  // namespace usv::python
