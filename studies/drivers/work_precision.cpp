#include "usvtrack/studies/drivers/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/reports/figures.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"

namespace usv {

namespace {

// eta on the output grid, as an observer of the run.
class EtaRecorder final : public SimulationObserver {
 public:
  void watch(const ClosedLoop& loop) { eta_block_ = &loop.layout().block(loop_state::eta); }
  void on_sample(double t, const double* y) override {
    times.push_back(t);
    eta.push_back(eta_block_->vec3(y));
  }
  std::vector<double> times;
  std::vector<Vec3> eta;

 private:
  const StateBlock* eta_block_ = nullptr;
};

struct Setting {
  WorkPrecisionPoint point;  // method and setting filled in
  std::vector<std::string> overrides;
};

std::string joined_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Setting tolerance_setting(const std::string& method, double rtol, double atol, const std::string& erk_pair = "") {
  Setting s;
  s.point.method = method;
  s.point.rtol = rtol;
  s.point.atol = atol;
  s.point.erk_pair = erk_pair;
  s.overrides = {"solver.method=" + std::string(method == "reference" ? "bdf" : method),
                 "solver.rtol=" + format_real(rtol), "solver.atol=" + format_real(atol)};
  if (!erk_pair.empty()) s.overrides.push_back("solver.erk_pair=" + erk_pair);
  // The reference holds its integrals (IAE) to its tolerances too, which CVODE does not by default.
  if (method == "reference") s.overrides.push_back("solver.quadrature_error_control=true");
  return s;
}

Setting rk4_setting(double step) {
  Setting s;
  s.point.method = "rk4";
  s.point.step = step;
  s.overrides = {"solver.method=rk4", "solver.step=" + format_real(step)};
  return s;
}

std::vector<std::string> joined(const std::vector<std::string>& base, const std::vector<std::string>& extra) {
  std::vector<std::string> all = base;
  all.insert(all.end(), extra.begin(), extra.end());
  return all;
}

}  // namespace

void check_work_precision_request(const WorkPrecisionRequest& r) {
  for (double tol : r.tolerances)
    if (!(tol > 0.0 && tol < 1.0))
      throw ConfigError("work-precision tolerance " + format_real(tol) + ": allowed 0 < rtol < 1");
  for (double step : r.rk4_steps)
    if (!(step > 0.0) || !std::isfinite(step))
      throw ConfigError("work-precision RK4 step " + format_real(step) + ": allowed a positive step in seconds");
  if (!(r.atol_ratio > 0.0) || !std::isfinite(r.atol_ratio))
    throw ConfigError("work-precision atol ratio " + format_real(r.atol_ratio) + ": allowed a positive number");
  const std::vector<std::string> adaptive = adaptive_method_names();
  for (const auto& m : r.methods)
    if (std::find(adaptive.begin(), adaptive.end(), m) == adaptive.end())
      throw ConfigError("work-precision method '" + printable(m) + "': allowed " + joined_names(adaptive) +
                        " (rk4 runs at the --steps)");
  for (const auto& p : r.erk_pairs)
    if (!explicit_pair_from_name(p))
      throw ConfigError("work-precision erk pair '" + printable(p) + "': allowed " + joined_names(explicit_pair_names()));
  const bool erk = std::find(r.methods.begin(), r.methods.end(), "erk") != r.methods.end();
  if (erk && r.erk_pairs.empty())
    throw ConfigError("work-precision: the method erk needs at least one erk pair; allowed " + joined_names(explicit_pair_names()));
  if ((r.tolerances.empty() || r.methods.empty()) && r.rk4_steps.empty())
    throw ConfigError(
        "work-precision: no setting to run (no tolerance or no method, and no RK4 step); allowed: at least one "
        "method with one tolerance, or one RK4 step");
}

namespace {

// Runs one setting into point and trace, through execute_run with the trace as its observer
// (writing no files): the run's status, reason, IAE, solver statistics and its wall and CPU
// time (SolverStats::cpu_s, the thread's). Failures are recorded, not thrown.
void run_setting(const WorkPrecisionRequest& request, const Setting& setting, WorkPrecisionPoint& point,
                 EtaRecorder& trace) {
  point = setting.point;
  try {
    const Scenario scenario(load_scenario_values(request.config, joined(request.overrides, setting.overrides)));
    trace.watch(scenario.loop());
    RunOptions options;
    options.observers = {&trace};
    const RunRecord run = execute_run(scenario, "", options);
    const SolverStats& stats = run.simulation.stats;
    point.cpu_s = stats.cpu_s;
    point.steps = stats.steps;
    point.rhs_evals = stats.rhs_evals;
    point.quadrature_rhs_evals = stats.quadrature_rhs_evals;
    point.wall_s = stats.wall_s;
    point.iae = run.metrics.iae;
    point.status = run.status;
    point.reason = run.failure_reason;
  } catch (const IoError&) {
    throw;  // the system failed, not the setting
  } catch (const std::exception& e) {
    point.status = RunStatus::failed;
    point.reason = e.what();
  }
}

void measure_errors(WorkPrecisionPoint& point, const EtaRecorder& trace, const WorkPrecisionPoint& reference,
                    const EtaRecorder& reference_trace) {
  if (point.status != RunStatus::completed) return;
  const auto& ref = reference_trace;
  const auto& own = trace;
  if (own.times.size() != ref.times.size()) {
    point.status = RunStatus::failed;
    point.reason = "its output grid has " + std::to_string(own.times.size()) + " samples, the reference's " +
                   std::to_string(ref.times.size());
    return;
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < own.eta.size(); ++k)
    worst = std::max(worst, (own.eta[k] - ref.eta[k]).cwiseAbs().maxCoeff());
  point.max_eta_error = worst;
  double iae_worst = 0.0;
  for (int i = 0; i < 3; ++i)
    iae_worst = std::max(iae_worst, std::abs(point.iae[i] - reference.iae[i]) / std::abs(reference.iae[i]));
  point.iae_relative_error = iae_worst;
}

// 12 significant digits: 1e-4 * 1e-2 is 1e-6, not 1.0000000000000002e-06.
double rounded(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return std::strtod(buffer, nullptr);
}

std::string setting_field(double v) { return v > 0.0 ? format_real(v) : ""; }

}  // namespace

WorkPrecisionOutcome run_work_precision(const WorkPrecisionRequest& request) {
  check_work_precision_request(request);
  // Bad values of the config or the overrides are refused before anything runs.
  load_scenario_values(request.config, request.overrides);

  std::vector<Setting> settings;
  settings.push_back(tolerance_setting("reference", request.reference_rtol, request.reference_atol));
  for (const auto& method : request.methods) {
    const std::vector<std::string> pairs = method == "erk" ? request.erk_pairs : std::vector<std::string>{""};
    for (const auto& pair : pairs)
      for (double rtol : request.tolerances)
        settings.push_back(tolerance_setting(method, rtol, rounded(rtol * request.atol_ratio), pair));
  }
  for (double step : request.rk4_steps) settings.push_back(rk4_setting(step));
  for (const auto& s : settings) load_scenario_values(request.config, joined(request.overrides, s.overrides));

  std::vector<WorkPrecisionPoint> points(settings.size());
  std::vector<EtaRecorder> traces(settings.size());
  parallel_for(settings.size(), request.jobs,
               [&](std::size_t i) { run_setting(request, settings[i], points[i], traces[i]); });

  WorkPrecisionOutcome outcome;
  outcome.reference = points[0];
  if (outcome.reference.status != RunStatus::completed)
    throw SolverError("the work-precision reference (CVODE BDF, rtol " + format_real(request.reference_rtol) +
                      ", atol " + format_real(request.reference_atol) + ") failed: " + outcome.reference.reason);
  outcome.samples = traces[0].times.size();
  for (std::size_t i = 1; i < points.size(); ++i) {
    measure_errors(points[i], traces[i], outcome.reference, traces[0]);
    outcome.points.push_back(points[i]);
  }

  write_file_atomically(request.out_dir + "/work_precision.csv", work_precision_csv(outcome));

  if (!request.figures) {
    outcome.figures_note = "figures not asked for";
  } else {
    const PlottingTool tool = find_plotting_tool(request.plot_script);
    if (!tool.available) {
      outcome.figures_note = tool.reason;
    } else {
      const PlotResult plotted = plot_folder(tool, request.out_dir);
      outcome.figures_drawn = plotted.ok;
      if (!plotted.ok)
        outcome.figures_note = request.plot_script + " failed; see " + request.out_dir + "/figures/plot.log";
    }
  }
  return outcome;
}

std::string work_precision_csv(const WorkPrecisionOutcome& outcome) {
  std::string csv = csv_line({"method", "rtol", "atol", "step", "erk_pair", "status", "reason", "max_eta_error",
                              "iae_relative_error", "iae_x", "iae_y", "iae_psi", "steps", "rhs_evals",
                              "quadrature_rhs_evals", "wall_s", "cpu_s"});
  auto row = [&](const WorkPrecisionPoint& p) {
    const bool measured = p.status == RunStatus::completed;
    const auto error = [&](double v) { return measured ? format_real(v) : std::string(); };
    csv += csv_line({p.method, setting_field(p.rtol), setting_field(p.atol), setting_field(p.step), p.erk_pair,
                     to_string(p.status), p.reason, error(p.max_eta_error), error(p.iae_relative_error),
                     error(p.iae[0]), error(p.iae[1]), error(p.iae[2]), std::to_string(p.steps),
                     std::to_string(p.rhs_evals), std::to_string(p.quadrature_rhs_evals), format_real(p.wall_s),
                     format_real(p.cpu_s)});
  };
  row(outcome.reference);
  for (const auto& p : outcome.points) row(p);
  return csv;
}

}  // namespace usv
