// The claim checks from Python: verify_run and verify_sweep, the code behind `usvtrack verify`,
// with the same checks of the scenario (a controller without the predefined-time manifold and
// without formula claims is refused), the same files (claims.json, claims.md, timeseries.csv with the Lyapunov signals) and
// the claims handed back as records. The GIL is released while the run is integrated and checked.
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "metrics_conversion.hpp"
#include "output_session.hpp"
#include "scenario_spec.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/claims/verify.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace py = pybind11;

namespace usv::python {

namespace {

py::dict named_numbers(const std::vector<std::pair<std::string, double>>& items) {
  py::dict out;
  for (const auto& [name, value] : items) out[py::str(name)] = value;
  return out;
}

// One claim as claims.json records it.
py::dict claim_record(const ClaimResult& claim) {
  py::dict out;
  out["name"] = claim.name;
  out["statement"] = claim.statement;
  out["inequality"] = claim.inequality;
  out["equations"] = claim.equations;
  out["verdict"] = verdict_name(claim.verdict);
  out["holds"] = verdict_holds(claim.verdict);
  out["measured"] = named_numbers(claim.measured);
  out["bound"] = named_numbers(claim.bound);
  // NaN when not known, as claims.json's null (an infinite margin measures nothing either).
  out["margin"] = std::isfinite(claim.margin) ? claim.margin : std::numeric_limits<double>::quiet_NaN();
  out["margin_unit"] = claim.margin_unit;
  out["time"] = claim.time ? py::object(py::float_(*claim.time)) : py::object(py::none());
  out["tolerance"] = claim.tolerance;
  out["note"] = claim.note;
  if (claim.confirmation) {
    const Confirmation& conf = *claim.confirmation;
    py::list runs;
    for (const auto& r : conf.runs) {
      py::dict run;
      run["rtol"] = r.rtol;
      run["atol"] = r.atol;
      run["step"] = r.step;
      run["output_interval"] = r.output_interval;
      run["status"] = r.status;
      run["verdict"] = r.verdict ? py::object(py::str(verdict_name(*r.verdict))) : py::object(py::none());
      run["excess"] = r.excess;  // NaN when unknown
      runs.append(run);
    }
    py::dict c;
    c["conclusion"] = conf.conclusion;
    c["summary"] = conf.summary;
    c["rule"] = conf.rule;
    c["runs"] = runs;
    out["confirmation"] = c;
  } else {
    out["confirmation"] = py::none();
  }
  return out;
}

// mode as run_scenario's (run_binding.cpp): owned, fresh or replace.
// claims: {name: formula} of the call, judged after the config's [claims] section.
py::dict verify(const ScenarioSpec& spec, const std::string& folder, const std::string& mode, bool figures,
                double s_tolerance, int confirm, const std::vector<std::pair<std::string, std::string>>& claims) {
  if (!(s_tolerance > 0.0))
    throw ConfigError("s_tolerance = " + format_real(s_tolerance) + "; allowed: a value > 0");
  if (confirm < 0 || confirm > 4)
    throw ConfigError("confirm = " + std::to_string(confirm) + "; allowed: 0 (no confirmation) to 4 levels");
  const FolderMode folder_mode = folder_mode_named(mode, false);
  VerifyOptions options;
  options.config_path = spec.config_path;
  options.figures = figures;
  options.sign_s_tolerance = s_tolerance;
  options.confirmation_levels = confirm;
  if (spec.source)
    for (const auto& c : spec.source->claims()) options.claims.push_back({c.name, c.formula, c.origin});
  for (const auto& [name, formula] : claims) options.claims.push_back({name, formula, "claims= of verify()"});
  VerifyRunResult result;
  std::string controller;
  {
    py::gil_scoped_release release;
    result = in_output_session([&] {
      const Scenario scenario(spec.values);
      (void)plan_verify(scenario, options);  // refuses a bad claim, or a law with none to check, before any file
      controller = scenario.controller_name();
      prepare_call_folder(folder, folder_mode);
      return verify_run(scenario, folder, options);
    });
  }
  py::list records;
  for (const auto& claim : result.claims) records.append(claim_record(claim));
  py::dict out;
  out["controller"] = controller;
  out["completed"] = result.run.simulation.completed;
  out["t_final"] = result.run.simulation.t_final;
  out["failure"] = failure_dict(result.run.simulation);
  out["claims"] = records;
  out["claims_applied"] = result.plan.applies;
  out["figures"] = result.figures_status;
  return out;
}

py::dict verify_runs(const std::string& sweep_folder, const std::string& out, const std::string& mode) {
  ClaimResult claim;
  {
    py::gil_scoped_release release;
    const FolderMode folder_mode = folder_mode_named(mode, false);
    claim = in_output_session([&] {
      const StudyFolderWords words = python_folder_words("folder");
      open_finished_folder(sweep_folder, words, false);  // a study still running, or stopped, before out is touched
      std::error_code ec;
      // out the sweep itself: written into (locked by verify_sweep), never replaced.
      if (!std::filesystem::equivalent(sweep_folder, out, ec)) prepare_call_folder(out, folder_mode);
      return verify_sweep(sweep_folder, out, words);
    });
  }
  return claim_record(claim);
}

}  // namespace

void bind_claims(py::module_& m) {
  m.def("verify_run", &verify, py::arg("scenario"), py::arg("folder"), py::arg("mode"), py::arg("figures") = false,
        py::arg("s_tolerance") = 1e-6, py::arg("confirm") = 2,
        py::arg("claims") = std::vector<std::pair<std::string, std::string>>{},
        "Checks the claims of section 4 (a law on the manifold) and the formula claims on a run as `usvtrack verify`; "
        "usvtrack.verify() wraps it.");
  m.def("verify_sweep", &verify_runs, py::arg("folder"), py::arg("out"), py::arg("mode"),
        "The cross-run claims of the runs of a sweep folder, as `usvtrack verify --sweep`.");
}

}  // namespace usv::python
