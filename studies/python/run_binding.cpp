// One run of a scenario through execute_run, the code behind `usvtrack run`: the same checks
// before anything is written, the same files (summary.json, timeseries.csv) in the folder, and
// the numbers of the run handed to Python as they are in memory. The GIL is released while the
// scenario is built and integrated: no Python is called on that path, so other Python threads run.
// Ctrl-C stops the run at its next step, as it stops `usvtrack run` (interruption.hpp).
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <string>

#include <csignal>

#include "interruption.hpp"
#include "output_session.hpp"
#include "metrics_conversion.hpp"
#include "scenario_spec.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

py::list events_list(const SimulationResult& simulation) {
  py::list events;
  for (const auto& e : simulation.events) {
    py::dict event;
    event["name"] = e.name;
    event["t"] = e.time;
    if (e.direction != 0) event["direction"] = e.direction > 0 ? "rising" : "falling";
    events.append(event);
  }
  return events;
}

py::dict record_dict(const std::string& controller, const RunRecord& record) {
  const SolverStats& stats = record.simulation.stats;
  py::dict out;
  out["controller"] = controller;
  out["status"] = to_string(record.status);
  out["reason"] = record.failure_reason;
  out["failure"] = failure_dict(record.simulation);
  out["metrics"] = metrics_dict(record.metrics);
  out["events"] = events_list(record.simulation);
  out["t_final"] = record.simulation.t_final;
  out["steps"] = stats.steps;
  out["rhs_evals"] = stats.rhs_evals;
  out["wall_s"] = stats.wall_s;
  return out;
}

py::dict run_scenario(const ScenarioSpec& spec, const std::string& folder, const std::string& mode_word) {
  const FolderMode mode = folder_mode_named(mode_word, false);
  check_output_size(spec.values, estimated_run_output(spec.values), "the run");
  RunRecord record;
  std::string controller;
  {
    py::gil_scoped_release release;
    record = in_output_session([&] {
      const Scenario scenario(spec.values);
      controller = scenario.controller_name();
      // As `usvtrack run`: a signal stops the run at its next step, and it writes nothing; the
      // handlers come first, so that a SIGTERM while the folder is made does not leave it behind.
      ScopedInterruptHandlers handlers(InterruptScope::run);
      // As `usvtrack run`: the folder is touched only once the run's objects are built.
      prepare_call_folder(folder, mode);
      RunOptions options;
      options.stop_on_interrupt = true;
      RunRecord done = execute_run(scenario, folder, options);
      if (done.status == RunStatus::interrupted) {
        const int signal = interrupt_signal();
        throw_run_interrupted(signal == 0 ? SIGINT : signal, done.simulation.t_final);
      }
      return done;
    });
  }
  return record_dict(controller, record);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run_scenario", &run_scenario, py::arg("scenario"), py::arg("folder"), py::arg("mode"),
        "Runs the scenario into folder (mode: owned, fresh or replace) and returns the run's status, metrics, "
        "events and cost as a dict; usvtrack.run() wraps it.");
}

}  // namespace usv::python
