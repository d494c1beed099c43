#include "usvtrack/studies/claims/verify.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>

#include "usvtrack/controllers/manifold_provider.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/core/user_parts.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/finished_folder.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/output_record.hpp"
#include "usvtrack/studies/execution/child_process.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/claims/claims_report.hpp"
#include "usvtrack/studies/execution/run_signals.hpp"

namespace usv {

namespace {

// A plugin's law behind the guard (core/user_parts.hpp) may be a ManifoldProvider too; its
// manifold() is then called through the guard.
const PredefinedTimeManifold& manifold_of(const Scenario& scenario) {
  const auto* provider = dynamic_cast<const ManifoldProvider*>(&law_behind(scenario.controller()));
  if (!provider)
    throw ConfigError("controller '" + scenario.controller_name() +
                      "' is not built on the predefined-time manifold of section 4.1, so the claims of "
                      "Theorems 1-3 do not apply to it; allowed: a controller implementing ManifoldProvider "
                      "(pt-ntsmc, adaptive-pt-ntsmc)");
  if (const UserCodeOrigin* origin = user_origin_of(scenario.controller()))
    return call_user_code(*origin, "manifold()", [&]() -> const PredefinedTimeManifold& { return provider->manifold(); });
  return provider->manifold();
}

const ReportValue* find_report(const ParameterReport& report, const std::string& name) {
  for (const auto& r : report)
    if (r.name == name) return &r;
  return nullptr;
}

std::optional<double> report_number(const ParameterReport& report, const std::string& name) {
  const ReportValue* r = find_report(report, name);
  if (!r || r->numbers.size() != 1) return std::nullopt;
  return r->numbers[0];
}

void put(std::vector<double>& row, double v) { row.push_back(v); }
void put(std::vector<double>& row, const Vec3& v) { row.insert(row.end(), v.data(), v.data() + 3); }

// The figures of scripts/plot_claims.py: "written (...)", "disabled (...)", or why they were not
// drawn (failed set: they were asked for).
std::string run_figures(const std::string& out_dir, const VerifyOptions& options, bool& failed) {
  failed = false;
  if (!options.figures) return "disabled (--no-figures)";
  failed = true;
  const std::string script =
      options.plot_script.empty() ? data_file("scripts/plot_claims.py") : options.plot_script;
  std::error_code ec;
  if (!std::filesystem::exists(script, ec)) return "not drawn: the plotting script '" + script + "' is missing";
  const std::string log = out_dir + "/figures.log";
  for (const char* pattern : {"claims_*.png", "figures.log"}) record_child_outputs(out_dir, pattern);
  const ChildResult ran = run_child_process(options.python, {path_argument(script), path_argument(out_dir)}, log);
  if (ran.ok()) std::filesystem::remove(log, ec);
  for (const char* pattern : {"claims_*.png", "figures.log"}) record_child_outputs_done(out_dir, pattern);
  if (ran.ok()) {
    failed = false;
    return "written (claims_*.png)";
  }
  if (ran.ended == ChildResult::Ended::not_started) return "not drawn: " + options.python + " " + ran.describe();
  // plot_claims.py exits with 3 when matplotlib cannot be imported.
  if (ran.ended == ChildResult::Ended::exited && ran.status == 3)
    return "not drawn: matplotlib is not available to " + options.python;
  return "not drawn: " + script + " " + ran.describe() + " (see figures.log)";
}

}  // namespace

ClaimContext claim_context(const Scenario& scenario, const VerifyOptions& options) {
  const PredefinedTimeManifold& manifold = manifold_of(scenario);
  const ParameterReport report = scenario.controller().parameters();
  ClaimContext ctx;
  ctx.manifold = manifold.parameters();
  ctx.solution = manifold.solution();
  if (const ReportValue* sw = find_report(report, "switching"))
    ctx.switching = sw->text == "sign" ? Switching::sign : Switching::sat;
  ctx.boundary_layer = report_number(report, "boundary_layer").value_or(ctx.boundary_layer);
  ctx.rho = report_number(report, "rho").value_or(ctx.rho);
  ctx.configured_l = report_number(report, "disturbance_bound_l");
  for (const auto& name : scenario.controller().state_names())
    if (name == "l_hat") ctx.adaptive = true;
  ctx.varsigma = report_number(report, "varsigma").value_or(0.0);
  ctx.L0 = report_number(report, "L0").value_or(0.0);
  ctx.t0 = scenario.span().t0;
  ctx.t_end = scenario.span().t_final;
  ctx.convergence_tolerance = scenario.loop().options().convergence_tolerance;
  ctx.sign_s_tolerance = options.sign_s_tolerance;
  return ctx;
}

bool built_on_manifold(const Scenario& scenario) {
  return dynamic_cast<const ManifoldProvider*>(&law_behind(scenario.controller())) != nullptr;
}

VerifyPlan plan_verify(const Scenario& scenario, const VerifyOptions& options) {
  VerifyPlan plan;
  plan.section4 = built_on_manifold(scenario);
  std::vector<FormulaClaimSpec> specs = options.claims;
  for (auto& c : controller_claims(scenario)) specs.push_back(std::move(c));
  if (!plan.section4 && specs.empty())
    throw ConfigError("controller '" + scenario.controller_name() +
                      "' is not built on the predefined-time manifold of section 4.1, so the claims of Theorems 1-3 "
                      "do not apply to it, and it declares no claim of its own; allowed: a controller implementing "
                      "ManifoldProvider (pt-ntsmc, adaptive-pt-ntsmc), or claims to check: --claim NAME=FORMULA, "
                      "--claims FILE, NAME = FORMULA lines in the config's [claims] section, claims={NAME: FORMULA} "
                      "in Python, or the law's Controller::claims() (docs/OUTPUTS.md, \"Claims as formulas\")");
  std::vector<std::string> signals;
  for (const auto& c : timeseries_columns(scenario)) signals.push_back(c.name);
  if (plan.section4) {
    bool adaptive = false;
    for (const auto& name : scenario.controller().state_names()) adaptive = adaptive || name == "l_hat";
    for (auto& name : verify_columns(adaptive))
      if (std::find(signals.begin(), signals.end(), name) == signals.end()) signals.push_back(std::move(name));
  }
  plan.formulas = check_formula_claims(specs, signals, claim_parameters(scenario));
  std::size_t own = 0;
  for (const auto& f : plan.formulas) own += f.spec.origin.rfind("controller '", 0) == 0;
  const std::size_t users = plan.formulas.size() - own;
  auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  plan.applies = (plan.section4 ? std::string("the claims of section 4 (the law is built on the predefined-time manifold)")
                                : "not the claims of section 4 (the law is not built on the predefined-time manifold)") +
                 "; " + count(users, "claim") + " given by the user, " + count(own, "claim") + " the law declares";
  return plan;
}

std::vector<std::string> verify_columns(bool adaptive) {
  std::vector<std::string> header{"t"};
  auto head = [&](const std::string& prefix, const char* const* names) {
    for (int i = 0; i < 3; ++i) header.push_back(prefix + names[i]);
  };
  auto names = [&](std::initializer_list<const char*> list) { header.insert(header.end(), list.begin(), list.end()); };
  const char* dof[3] = {"x", "y", "psi"};
  const char* body[3] = {"X", "Y", "N"};
  head("", dof);
  names({"x_d", "y_d", "psi_d"});
  head("e_", dof);
  head("X_", dof);
  head("Xdot_", dof);
  head("s_", dof);
  head("s_dot_", dof);
  names({"s_norm", "s_abs_max", "layer_h", "inside_layer", "V1", "dV1_dt"});
  head("d_l_", dof);
  names({"d_l_norm", "saturation_deficit_norm", "H", "Minv_norm", "d_l_norm_over_H"});
  head("tau_cmd_", body);
  head("tau_", body);
  head("V2_", dof);
  head("dV2_dt_", dof);
  head("lemma2_rhs_", dof);
  if (adaptive) names({"l_hat", "l_hat_dot", "V3", "dV3_dt", "Upsilon", "minus_Upsilon_sqrt_V3"});
  return header;
}

std::vector<std::vector<double>> verify_rows(const LyapunovTrace& trace, const ClaimContext& ctx) {
  const bool adaptive = trace.adaptive();
  std::optional<AdaptiveSeries> a;
  if (adaptive) a = adaptive_series(trace, ctx, estimated_disturbance_bound(trace));
  Lemma2Constants lemma[3];
  for (int i = 0; i < 3; ++i) lemma[i] = lemma2_for_X(ctx.manifold, ctx.solution.a[i], ctx.solution.X0[i]);
  const double layer = ctx.switching == Switching::sat ? ctx.boundary_layer : ctx.sign_s_tolerance;
  std::vector<std::vector<double>> rows;
  rows.reserve(trace.samples.size());
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const auto& s = trace.samples[k];
    std::vector<double> o;
    put(o, s.t);
    put(o, s.loop.eta);
    put(o, s.loop.eta_d);
    put(o, s.eta_e);
    put(o, s.X);
    put(o, s.Xdot);
    put(o, s.s);
    put(o, s.s_dot);
    const double s_inf = s.s.cwiseAbs().maxCoeff();
    put(o, s.s.norm());
    put(o, s_inf);
    put(o, layer);
    put(o, s_inf <= layer ? 1.0 : 0.0);
    put(o, s.V1);
    put(o, s.dV1);
    put(o, s.d_l);
    put(o, s.d_l.norm());
    put(o, s.saturation_deficit.norm());
    put(o, s.H);
    put(o, s.Minv_norm);
    put(o, s.d_l.norm() / s.H);
    put(o, s.loop.tau_commanded);
    put(o, s.loop.tau_applied);
    for (int i = 0; i < 3; ++i) put(o, 0.5 * s.X[i] * s.X[i]);  // eq. (38)
    for (int i = 0; i < 3; ++i) put(o, s.X[i] * s.Xdot[i]);     // eq. (39)
    for (int i = 0; i < 3; ++i) put(o, -lemma[i].c * std::pow(0.5 * s.X[i] * s.X[i], lemma[i].eps));  // eq. (12)
    if (adaptive) {
      put(o, s.l_hat);
      put(o, s.l_hat_dot);
      put(o, a->V3[k]);
      put(o, a->dV3[k]);
      put(o, a->Upsilon[k]);
      put(o, -a->Upsilon[k] * std::sqrt(a->V3[k]));
    }
    rows.push_back(std::move(o));
  }
  return rows;
}

std::string verify_timeseries_csv(const LyapunovTrace& trace, const ClaimContext& ctx) {
  std::ostringstream o;
  o << csv_line(verify_columns(trace.adaptive()));
  for (const auto& row : verify_rows(trace, ctx)) {
    for (std::size_t c = 0; c < row.size(); ++c) o << (c ? "," : "") << format_real(row[c]);
    o << '\n';
  }
  return o.str();
}

namespace {

// timeseries.csv of a law without the manifold: the run's own columns.
std::string signals_csv(const std::vector<SignalColumn>& columns, const std::vector<std::vector<double>>& values) {
  std::vector<std::string> header;
  for (const auto& c : columns) header.push_back(c.name);
  std::ostringstream o;
  o << csv_line(header);
  const std::size_t rows = values.empty() ? 0 : values.front().size();
  for (std::size_t k = 0; k < rows; ++k) {
    for (std::size_t c = 0; c < values.size(); ++c) o << (c ? "," : "") << format_real(values[c][k]);
    o << '\n';
  }
  return o.str();
}

// The run and its claims, the part of verify that a confirmation repeats.
VerifyRunResult evaluate_scenario(const Scenario& scenario, const VerifyOptions& options) {
  VerifyRunResult result;
  result.plan = plan_verify(scenario, options);
  // The run's signals are kept only for formula claims to read (a law without the manifold has some).
  SignalRecorder signals(scenario);
  std::optional<LyapunovRecorder> lyapunov;
  RunOptions run_options;
  if (!result.plan.formulas.empty()) run_options.observers.push_back(&signals);
  if (result.plan.section4) {
    result.context = claim_context(scenario, options);
    lyapunov.emplace(scenario, manifold_of(scenario));
    run_options.observers.push_back(&*lyapunov);
  }
  result.run = execute_run(scenario, "", run_options);
  const SimulationResult& simulation = result.run.simulation;
  result.columns = signals.columns();
  result.values = signals.values();
  if (lyapunov) {
    result.trace = lyapunov->take();
    result.trace.eta_e_convergence = result.run.metrics.convergence_time;
    result.trace.eta_e_convergence_overall = result.run.metrics.convergence_time_overall;
    result.context.t_end = simulation.t_final;
    result.context.completed = simulation.completed;
    result.claims = evaluate_run_claims(result.trace, result.context);
  }
  if (!result.plan.formulas.empty()) {
    // Section 4's columns join the run's for a law on the manifold (the run's own first where both
    // have a name: the same sample, the same value).
    std::vector<SignalColumn> columns = result.columns;
    std::vector<std::vector<double>> values = result.values;
    if (lyapunov) {
      const std::vector<std::string> names = verify_columns(result.trace.adaptive());
      const std::vector<std::vector<double>> rows = verify_rows(result.trace, result.context);
      for (std::size_t c = 0; c < names.size(); ++c) {
        columns.push_back({names[c], ""});
        std::vector<double> column;
        column.reserve(rows.size());
        for (const auto& row : rows) column.push_back(row[c]);
        values.push_back(std::move(column));
      }
    }
    std::map<std::string, double> parameters = claim_parameters(scenario);
    parameters["t_end"] = simulation.t_final;
    const ClaimSignals run_signals = claim_signals(columns, values, std::move(parameters));
    for (const auto& claim : result.plan.formulas)
      result.claims.push_back(judge_formula_claim(claim, run_signals, simulation.completed));
  }
  return result;
}

double excess_of(const ClaimResult& c) {
  if (c.verdict != Verdict::violated) return 0.0;
  return std::isfinite(c.margin) ? -c.margin : std::numeric_limits<double>::quiet_NaN();
}

std::string short_number(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The settings of confirmation level k: rtol and atol (and rk4's step) divided by 10^k, the
// output interval by 2^k, so that a sampled signal is also looked at between the samples it had.
ConfirmationRun level_settings(const ParameterValues& values, int k) {
  ConfirmationRun run;
  const double f = std::pow(10.0, -k);
  run.rtol = values.real("solver.rtol") * f;
  run.atol = values.real("solver.atol") * f;
  run.step = values.real("solver.step") * f;
  run.output_interval = values.real("simulation.output_interval") / std::pow(2.0, k);
  return run;
}

// Repeats the run at tighter settings for every claim violated in it (docs/OUTPUTS.md, claims.json's
// "confirmation"): a violation whose excess falls to 0, or by confirmation_shrink, at every level is
// numerical; one that stays, or comes back at a finer sampling, is confirmed.
void confirm_violations(const Scenario& scenario, VerifyRunResult& result, const VerifyOptions& options) {
  std::vector<ClaimResult*> violated;
  for (auto& c : result.claims)
    if (c.verdict == Verdict::violated) violated.push_back(&c);
  if (violated.empty() || options.confirmation_levels <= 0) return;
  const ParameterValues& values = scenario.values();
  const ParameterSchema schema = scenario_schema();
  const bool fixed_step = values.text("solver.method") == "rk4";
  std::vector<ConfirmationRun> levels;
  std::vector<std::vector<ClaimResult>> level_claims;
  for (int k = 0; k <= options.confirmation_levels; ++k) {
    ConfirmationRun run = level_settings(values, k);
    if (k == 0) {
      run.status = to_string(result.run.status);
      levels.push_back(run);
      level_claims.push_back(result.claims);
      continue;
    }
    try {
      ParameterValues tighter = values.with("solver.rtol", format_real(run.rtol), schema)
                                    .with("solver.atol", format_real(run.atol), schema);
      if (fixed_step) tighter = tighter.with("solver.step", format_real(run.step), schema);
      if (run.output_interval > 0.0)
        tighter = tighter.with("simulation.output_interval", format_real(run.output_interval), schema);
      const Scenario repeated(tighter);
      VerifyRunResult again = evaluate_scenario(repeated, options);
      run.status = again.run.status == RunStatus::completed ? std::string("completed")
                                                           : std::string(to_string(again.run.status)) + ": " + again.run.failure_reason;
      levels.push_back(run);
      level_claims.push_back(again.run.status == RunStatus::completed ? std::move(again.claims) : std::vector<ClaimResult>{});
    } catch (const ConfigError& e) {
      run.status = std::string("not run: ") + e.what();
      levels.push_back(run);
      level_claims.emplace_back();
    }
  }
  const std::string setting = fixed_step ? "step" : "rtol";
  auto setting_of = [&](const ConfirmationRun& r) { return short_number(fixed_step ? r.step : r.rtol); };
  for (ClaimResult* c : violated) {
    Confirmation conf;
    conf.rule = "repeated with rtol and atol" + std::string(fixed_step ? " and the rk4 step" : "") +
                " divided by 10 and the output interval by 2 at each of " + std::to_string(options.confirmation_levels) +
                " levels; numerical when at every level the excess falls to 0 or by a factor " +
                short_number(options.confirmation_shrink) +
                " or more (it vanishes like an integration error), confirmed otherwise";
    conf.runs.reserve(levels.size());
    const ConfirmationRun* last = nullptr;  // the tightest run that gave a verdict
    for (std::size_t k = 0; k < levels.size(); ++k) {
      ConfirmationRun r = levels[k];
      for (const auto& other : level_claims[k])
        if (other.name == c->name) {
          r.verdict = other.verdict;
          r.excess = excess_of(other);
        }
      conf.runs.push_back(r);
      if (r.verdict) last = &conf.runs.back();
    }
    const ConfirmationRun& first = conf.runs.front();
    // Shrinking at every tightening that ran, by confirmation_shrink or more (an excess that
    // vanishes and comes back at a finer sampling is not shrinking).
    bool shrinking = true;
    const ConfirmationRun* previous = &first;
    for (const auto& r : conf.runs) {
      if (&r == &first || !r.verdict) continue;
      const bool falls = r.excess == 0.0 || (std::isfinite(previous->excess) && std::isfinite(r.excess) &&
                                             r.excess * options.confirmation_shrink <= previous->excess);
      shrinking = shrinking && falls;
      previous = &r;
    }
    const std::string unit = c->margin_unit.empty() ? "" : " " + c->margin_unit;
    std::string trail;
    for (const auto& r : conf.runs)
      if (r.verdict) trail += (trail.empty() ? "" : ", ") + short_number(r.excess);
    if (!last || last == &conf.runs.front()) {
      conf.conclusion = "unconfirmed";
      conf.summary = "unconfirmed: no run at tighter settings gave a verdict (" + conf.runs.back().status + ")";
    } else if (*last->verdict != Verdict::violated && shrinking) {
      conf.conclusion = "numerical";
      conf.summary = "numerical: the claim " + std::string(verdict_name(*last->verdict)) + " at " + setting + " " +
                     setting_of(*last) + " (excess " + trail + unit + " as " + setting + " goes from " +
                     setting_of(first) + " to " + setting_of(*last) + ")";
    } else if (shrinking) {
      conf.conclusion = "numerical";
      conf.summary = "numerical: the excess shrinks from " + short_number(first.excess) + " to " +
                     short_number(last->excess) + unit + " as " + setting + " goes from " + setting_of(first) +
                     " to " + setting_of(*last) + " (" + trail + ")";
    } else {
      conf.conclusion = "confirmed";
      conf.summary = "violated, confirmed at " + setting + " " + setting_of(*last) + ": the excess is " + trail + unit +
                     " as " + setting + " goes from " + setting_of(first) + " to " + setting_of(*last);
    }
    if (conf.conclusion == "numerical") c->verdict = Verdict::numerical;
    c->note += (c->note.empty() ? "" : "; ") + conf.summary;
    c->confirmation = std::move(conf);
  }
}

}  // namespace

VerifyRunResult verify_run(const Scenario& scenario, const std::string& out_dir, const VerifyOptions& options) {
  VerifyRunResult result = evaluate_scenario(scenario, options);
  confirm_violations(scenario, result, options);
  const SimulationResult& simulation = result.run.simulation;
  if (out_dir.empty()) return result;

  if (result.plan.section4) {
    write_file_atomically(out_dir + "/timeseries.csv", verify_timeseries_csv(result.trace, result.context));
  } else {
    write_file_atomically(out_dir + "/timeseries.csv", signals_csv(result.columns, result.values));
  }
  ClaimsHeader header;
  header.facts = {{"controller", scenario.controller_name()},
                  {"config", options.config_path.empty() ? "(defaults)" : options.config_path},
                  {"status", to_string(result.run.status)},
                  {"claims applied", result.plan.applies}};
  if (result.plan.section4) header.facts.push_back({"switching", result.context.switching == Switching::sat ? "sat" : "sign"});
  header.facts.insert(header.facts.end(), {{"saturation", scenario.values().text("saturation.enabled")},
                                           {"disturbance", scenario.values().text("disturbance.type")},
                                           {"initial.eta", scenario.values().text("initial.eta")}});
  header.numbers = {{"t_end", simulation.t_final}};
  if (result.plan.section4)
    header.numbers.insert(header.numbers.end(), {{"predefined_time", result.context.manifold.predefined_time},
                                                 {"settling_time", result.context.manifold.settling_time},
                                                 {"boundary_layer_h", result.context.boundary_layer},
                                                 {"l_estimated_from_run", estimated_disturbance_bound(result.trace)}});
  if (!result.run.failure_reason.empty()) header.facts.push_back({"failure", result.run.failure_reason});
  for (const auto& p : scenario.controller().parameters()) {
    std::string v = p.text;
    for (std::size_t i = 0; i < p.numbers.size(); ++i) v += (i ? ", " : "") + format_real(p.numbers[i]);
    header.facts.push_back({"controller." + p.name, v});
  }
  if (result.plan.section4) {
    result.figures_status = run_figures(out_dir, options, result.figures_failed);
  } else {
    result.figures_status = "none: the figures of scripts/plot_claims.py show section 4's functions, which a law "
                            "without the predefined-time manifold has not";
  }
  header.facts.push_back({"figures", result.figures_status});
  if (result.plan.section4)
    header.notes = {
        "l_estimated_from_run: l is not known in closed form; it is estimated as the largest ||dbar_l|| / H seen in "
        "this run, dbar_l of eq. (7) computed from the plant and the nominal model (including what the actuator "
        "withholds)",
        "dV1/dt = s^T s_dot with s_dot from eq. (29) (factor 1 - b gamma |X|^gamma, PAPER-NOTES note 1) at the plant's "
        "actual acceleration, not by finite differences",
        "times 'into band' are when |X_i| or |eta_e,i| enters the band " +
            band_text(result.context.convergence_tolerance) +
            " for good; the predicted time into the band is T_0i minus the time eq. (37) needs from the band's edge to 0"};
  if (!result.plan.formulas.empty())
    header.notes.push_back(
        "a formula claim's margin is its robustness (signal temporal logic, sample-based: the output samples, "
        "nothing interpolated between them): how far the run is from the other verdict, in the unit of its "
        "predicates' signal when they share one");
  std::ostringstream json, md;
  write_claims_json(json, header, result.claims);
  write_claims_markdown(md, (result.plan.section4 ? "Claims of section 4: " : "Claims: ") + scenario.controller_name(),
                        header, result.claims);
  write_file_atomically(out_dir + "/claims.json", json.str());
  write_file_atomically(out_dir + "/claims.md", md.str());
  return result;
}

ClaimResult verify_sweep(const std::string& sweep_dir, const std::string& out_dir, const StudyFolderWords& words) {
  open_finished_folder(sweep_dir, words, false);  // refused before anything is locked
  std::error_code ec;
  // Into the sweep's own folder: locked first, so that no writer starts there while it is read and
  // the claims are written (another writer holding it was refused above, naming its pid).
  if (std::filesystem::equivalent(sweep_dir, out_dir, ec)) prepare_output_dir(out_dir, OutputMode::resume);
  const std::vector<RunSummary> runs = read_run_summaries(open_finished_folder(sweep_dir, words));
  const ClaimResult claim = evaluate_predefined_time_property(runs);
  ClaimsHeader header;
  header.facts = {{"sweep", sweep_dir}};
  header.numbers = {{"runs", double(runs.size())}};
  for (const auto& r : runs) {
    std::string line = r.folder + ": controller " + r.controller + ", initial.eta = " +
                       (r.initial_eta.empty() ? "?" : r.initial_eta) + ", T = " +
                       (r.predefined_time ? format_real(*r.predefined_time) : std::string("-")) +
                       " s, convergence at " +
                       (r.convergence_time_overall ? format_real(*r.convergence_time_overall) + " s"
                                                   : std::string("(not converged)")) +
                       ", duration " + format_real(r.duration) + " s";
    header.notes.push_back(line);
  }
  std::ostringstream json, md;
  write_claims_json(json, header, {claim});
  write_claims_markdown(md, "Cross-run claims", header, {claim});
  write_file_atomically(out_dir + "/claims.json", json.str());
  write_file_atomically(out_dir + "/claims.md", md.str());
  return claim;
}

}  // namespace usv
