#include "usvtrack/studies/execution/run.hpp"

#include <sundials/sundials_config.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <type_traits>
#include <variant>

#include "usvtrack/core/settling.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/windup_signals.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"
#include "usvtrack/studies/records/control_effort.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario_settings.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/run_signals.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"
#include "usvtrack/build_info.hpp"

namespace usv {

namespace {

// Streams one CSV row per output sample; the row is re-evaluated through the closed loop
// so that every recorded quantity is exactly what the right-hand side saw.
class TimeSeriesWriter final : public SimulationObserver {
 public:
  TimeSeriesWriter(const Scenario& scenario, std::ostream* csv, std::ostream* errors, SettlingTracker& tracker,
                   bool stop_on_interrupt)
      : scenario_(scenario), csv_(csv), errors_(errors), stop_on_interrupt_(stop_on_interrupt), tracker_(tracker),
        controller_state_(scenario.loop().layout().block(loop_state::controller_state)), ydot_(scenario.loop().size()),
        controller_signals_(scenario.controller().signal_names().size()),
        disturbance_signals_(scenario.disturbance().signal_names().size()),
        actuator_signals_(scenario.actuator().signal_names().size()),
        effort_(scenario.span().output_interval, scenario.settings().simulation.chattering_cutoff) {
    const auto names = scenario.controller().signal_names();
    for (std::size_t k = 0; k < names.size(); ++k)
      for (int w = 0; w < 2; ++w)
        if (names[k] == windup_names[w]) windup_[w].index = k;
    if (csv_) write_header();
    if (errors_) {
      *errors_ << csv_line({"t", "e_x", "e_y", "e_psi"});
      const double interval = scenario.span().output_interval;
      const double wanted = scenario.settings().output.errors_interval;
      if (interval > 0.0) errors_stride_ = static_cast<std::size_t>(std::max<long>(1, std::lround(wanted / interval)));
    }
  }

  void on_sample(double t, const double* y) override {
    if (user_fault_) return;
    LoopSample s;
    const auto& loop = scenario_.loop();
    try {
      if (!csv_) {  // only the control part is kept: the plant and the disturbance (the wave loads) are not needed
        const bool windup = windup_[0].index || windup_[1].index;
        loop.control(t, y, s, windup ? controller_signals_.data() : nullptr);
        accumulate(s);
        return;
      }
      loop.evaluate(t, y, ydot_.data(), s, controller_signals_.data(), disturbance_signals_.data());
    } catch (const UserCodeError& e) {
      // A user part failed at an output sample (its signals are asked only there): the run stops at
      // the next step and fails with this reason; the rows before stay whole.
      user_fault_ = e.what();
      return;
    }
    accumulate(s);
    timeseries_row(s, controller_state_.in(y), controller_state_.size, controller_signals_, disturbance_signals_, row_);
    sensing_row(loop, s, y, row_);
    append_actuator_signals(scenario_, s, y, actuator_signals_, row_);
    std::ostream& o = *csv_;
    for (std::size_t c = 0; c < row_.size(); ++c) o << (c ? "," : "") << format_real(row_[c]);
    o << '\n';
  }

  void on_event(const EventRecord& event, const double*) override { tracker_.on_event(event); }
  bool stop_requested() const override { return user_fault_ || (stop_on_interrupt_ && interrupt_requested()); }

  // Why a user part failed at an output sample, if it did.
  const std::optional<std::string>& user_fault() const { return user_fault_; }

  // Over the output samples: peak |tau_i| applied and commanded, total variation of tau_i, and
  // how many samples had |tau_cmd,i| above the actuator's limit.
  const Vec3& peak_tau() const { return peak_tau_; }
  const Vec3& peak_tau_commanded() const { return peak_commanded_; }
  const Vec3& tau_total_variation() const { return effort_.total_variation(); }
  std::array<std::optional<double>, 3> tau_high_frequency_fraction() { return effort_.high_frequency_fraction(); }
  const std::array<std::size_t, 3>& saturated_samples() const { return saturated_; }
  std::size_t samples() const { return samples_; }

  // What the law's anti-windup did (core/windup_signals.hpp), for the integral [0] and the
  // estimate [1]: present when the law writes that signal.
  struct WindupActivity {
    std::optional<std::size_t> index;  // of the signal among the controller's
    std::size_t active_samples = 0;    // samples with a non-zero correction
    double largest = 0.0;
  };
  const std::array<WindupActivity, 2>& windup() const { return windup_; }

 private:
  static constexpr std::array<const char*, 2> windup_names{windup_signal::integral, windup_signal::estimate};
  // The names of the states and signals are the controller's and the disturbance's (a plugin's
  // or a Python controller's too): csv_line quotes any that needs it.
  void write_header() {
    std::vector<std::string> header;
    for (const auto& c : timeseries_columns(scenario_)) header.push_back(c.name);
    *csv_ << csv_line(header);
  }

  void accumulate(const LoopSample& s) {
    tracker_.on_sample(s.t, s.eta_e);
    if (errors_ && samples_ % errors_stride_ == 0)
      *errors_ << format_real(s.t) << ',' << format_real(s.eta_e[0]) << ',' << format_real(s.eta_e[1]) << ','
               << format_real(s.eta_e[2]) << '\n';
    const Vec3& tau = s.tau_applied;
    peak_tau_ = peak_tau_.cwiseMax(tau.cwiseAbs());
    peak_commanded_ = peak_commanded_.cwiseMax(s.tau_commanded.cwiseAbs());
    effort_.add(tau);
    const Vec3 limits = scenario_.loop().parts().actuator.limits();
    for (int i = 0; i < 3; ++i) saturated_[i] += std::abs(s.tau_commanded[i]) > limits[i];
    for (auto& w : windup_)
      if (w.index) {
        const double correction = controller_signals_[*w.index];
        w.active_samples += correction > 0.0;
        w.largest = std::max(w.largest, correction);
      }
    ++samples_;
  }

  const Scenario& scenario_;
  std::ostream* csv_;
  std::ostream* errors_;
  bool stop_on_interrupt_;
  std::size_t errors_stride_ = 1;
  Vec3 peak_tau_ = Vec3::Zero(), peak_commanded_ = Vec3::Zero();
  std::array<std::size_t, 3> saturated_{0, 0, 0};
  std::size_t samples_ = 0;
  SettlingTracker& tracker_;
  const StateBlock& controller_state_;
  std::vector<double> ydot_, controller_signals_, disturbance_signals_, actuator_signals_, row_;
  std::optional<std::string> user_fault_;
  std::array<WindupActivity, 2> windup_;
  ControlEffortMeter effort_;  // the total variation and the spectrum of tau_applied
};

void write_vec(JsonWriter& j, const Vec3& v) { j.array({v[0], v[1], v[2]}); }

// The disturbance's diagnostics about one thing (the host, or the realisation), as an object.
void write_diagnostics(JsonWriter& j, const Diagnostics& diagnostics, Diagnostic::About about) {
  j.begin_object();
  for (const Diagnostic& d : diagnostics) {
    if (d.about != about) continue;
    j.key(d.name);
    std::visit([&](const auto& v) { j.value(v); }, d.value);
  }
  j.end_object();
}

void json_scalar(JsonWriter& j, double v) { j.value(v); }
void json_scalar(JsonWriter& j, const std::optional<double>& v) { v ? j.value(*v) : j.null(); }
void json_scalar(JsonWriter& j, bool v) { j.value(v); }
void json_scalar(JsonWriter& j, const std::optional<bool>& v) { v ? j.value(*v) : j.null(); }
void json_scalar(JsonWriter& j, int v) { j.value(v); }
void json_scalar(JsonWriter& j, std::size_t v) { j.value(static_cast<long>(v)); }

// summary.json's "metrics": every field of studies/records/result_fields.hpp, a 3-component field as an array.
void write_metrics_json(JsonWriter& j, const RunMetrics& m) {
  visit_run_metrics(m, [&](const FieldInfo& field, const auto& value) {
    j.key(field.name);
    const bool three = field.axes != FieldAxes::none;
    if (three) j.begin_array();
    for_each_column(field, value, [&](const Column&, const auto& scalar) { json_scalar(j, scalar); });
    if (three) j.end_array();
  });
}

}  // namespace

std::vector<std::string> input_file_keys(const ParameterValues& values) {
  std::vector<std::string> keys;
  for (const std::string& section : {values.text("disturbance.type"), values.text("controller.name")}) {
    const std::string key = section + ".file";
    const auto it = values.all().find(key);
    if (it != values.all().end() && !it->second.empty()) keys.push_back(key);
  }
  return keys;
}

void OutputEstimate::add(const OutputEstimate& other, double times) {
  summaries += other.summaries * times;
  timeseries += other.timeseries * times;
  errors += other.errors * times;
  tables += other.tables * times;
  wave_file += other.wave_file * times;
}

OutputEstimate estimated_run_output(const ParameterValues& values) {
  constexpr double bytes_per_number = 20.0;  // a shortest-form double and its comma
  constexpr double series_columns = 48.0;    // the fixed columns and room for states and signals
  constexpr double error_columns = 4.0;      // t and the three errors
  const auto simulation = read_parameters<SimulationSettings>(values, scenario_section::simulation);
  const auto output = read_parameters<OutputSettings>(values, scenario_section::output);
  const double duration = simulation.duration;
  const double interval = simulation.output_interval;
  const double rows = interval > 0.0 ? std::floor(duration / interval) + 2.0 : 2.0;
  OutputEstimate e;
  e.summaries = 8e3;
  if (output.timeseries) e.timeseries = rows * series_columns * bytes_per_number;
  if (output.errors) {
    const double stride = interval > 0.0 ? std::max(1.0, std::round(output.errors_interval / interval)) : 1.0;
    e.errors = rows / stride * error_columns * bytes_per_number;
  }
  return e;
}

namespace {

std::string gigabytes(double bytes) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  return text;
}

}  // namespace

void check_output_size(const ParameterValues& values, const OutputEstimate& e, const std::string& what) {
  const auto simulation = read_parameters<SimulationSettings>(values, scenario_section::simulation);
  const auto output = read_parameters<OutputSettings>(values, scenario_section::output);
  const double limit = output.max_bytes;
  if (e.total() <= limit) return;
  std::string parts, allowed;
  const auto part = [&](double bytes, const std::string& name, const std::string& remedy) {
    if (bytes < 0.01 * e.total()) return;  // too small to be worth naming
    parts += (parts.empty() ? "" : ", ") + name + " " + gigabytes(bytes);
    if (!remedy.empty()) allowed += remedy + "; ";
  };
  part(e.timeseries, "timeseries.csv",
       "output.timeseries = false or a longer simulation.output_interval (now " + format_real(simulation.output_interval) + " s)");
  part(e.errors, "errors.csv",
       "output.errors = false or a longer output.errors_interval (now " + format_real(output.errors_interval) + " s)");
  part(e.summaries, "summary.json", "");
  part(e.tables, "the study's tables and journal", "");
  part(e.wave_file, "the wave file",
       "fewer waves.frequency_bands or waves.directions (now " + values.text("waves.frequency_bands") + " x " +
           values.text("waves.directions") + ")");
  if (e.timeseries + e.errors >= 0.01 * e.total())
    allowed += "a shorter simulation.duration (now " + format_real(simulation.duration) + " s); ";
  if (e.summaries + e.tables >= 0.01 * e.total() && what.rfind("the study", 0) == 0) allowed += "fewer runs; ";
  throw ConfigError(what + " would write about " + gigabytes(e.total()) + " (" + parts + "), more than output.max_bytes = " +
                    gigabytes(limit) + "; allowed: " + allowed + "or a larger output.max_bytes");
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

RunRecord execute_run(const Scenario& scenario, const std::string& out_dir, const RunOptions& run_options) {
  const RunInProgress in_progress(out_dir);  // for the report of a process user code ends (user_exit.hpp)
  const auto& loop = scenario.loop();
  const std::vector<double> y0 = scenario.initial_state();
  const Vec3 tol = loop.options().convergence_tolerance;

  // A user part may fail from its first call on (the reference at t0): the run then fails where it
  // starts, with a summary that says why.
  std::array<bool, 3> initially_below{};
  std::optional<std::string> start_fault;
  try {
    std::vector<double> g(3);
    loop.witness_values(scenario.span().t0, y0.data(), g.data());
    for (int i = 0; i < 3; ++i) initially_below[i] = g[i] < 0.0;
  } catch (const UserCodeError& e) {
    start_fault = e.what();
  }
  const SettlingOptions& settling = scenario.settling_options();
  SettlingTracker tracker({"converged.x", "converged.y", "converged.psi"}, initially_below, settling);

  const OutputSettings& output = scenario.settings().output;
  const bool want_csv = !out_dir.empty() && output.timeseries;
  std::optional<AtomicFile> csv, errors;  // an exception never leaves a temporary file behind
  if (want_csv) csv.emplace(out_dir + "/timeseries.csv");
  if (!out_dir.empty() && output.errors) errors.emplace(out_dir + "/errors.csv");
  TimeSeriesWriter writer(scenario, csv ? &csv->stream() : nullptr, errors ? &errors->stream() : nullptr, tracker,
                          run_options.stop_on_interrupt);
  // The run's own recording first, then the caller's observers, on the same samples and events.
  SimulationObservers observers{&writer};
  observers.insert(observers.end(), run_options.observers.begin(), run_options.observers.end());

  RunRecord record;
  try {
    if (start_fault) throw UserCodeError(*start_fault);
    record.simulation = simulate(loop, y0, scenario.span(), scenario.solver_options(), observers);
  } catch (const IoError&) {
    throw;  // the system failed the run (its files), not the run itself
  } catch (const std::exception& e) {
    // Raised outside CVODE's callbacks (the first output sample, the solver's set-up): the run
    // failed where it started; the summary says why instead of being left unwritten.
    record.simulation = SimulationResult{};
    record.simulation.t_final = scenario.span().t0;
    record.simulation.y_final = y0;
    record.failure_reason = std::string("exception while simulating: ") + e.what();
  }
  if (writer.user_fault()) {
    // The writer stopped the run (not a signal): it failed at that sample, which came first.
    record.simulation.completed = false;
    record.simulation.interrupted = false;
  }
  record.status = record.simulation.completed     ? RunStatus::completed
                  : record.simulation.interrupted ? RunStatus::interrupted
                                                  : RunStatus::failed;
  if (record.simulation.interrupted) return record;  // nothing is written; the temporary files go with csv, errors
  if (writer.user_fault()) {
    record.failure_reason = "at an output sample: " + *writer.user_fault();
  } else if (record.simulation.failure) {
    const auto& f = *record.simulation.failure;
    record.failure_reason = f.flag_name + " at t = " + format_real(f.time) + ": " + f.message;
  } else if (!record.simulation.completed && record.failure_reason.empty()) {
    record.failure_reason = "the simulation stopped at t = " + format_real(record.simulation.t_final);
  }
  // The reference where the run ended, for final_state.eta_e: the last call of the run into a part
  // a user may bring, made before anything is written.
  try {
    record.final_reference = scenario.reference().at(record.simulation.t_final).position;
  } catch (const UserCodeError& e) {
    if (record.status == RunStatus::completed) {
      record.status = RunStatus::failed;
      record.failure_reason = e.what();
    }
  }

  const double* y = record.simulation.y_final.data();
  const StateLayout& layout = loop.layout();
  auto& m = record.metrics;
  m.iae = layout.block(loop_state::iae).vec3(y);
  m.itae = layout.block(loop_state::itae).vec3(y);
  m.control_energy = layout.block(loop_state::control_energy).vec3(y);
  m.duration = record.simulation.t_final - scenario.span().t0;
  m.tolerance = tol;
  m.settling_hold = settling.hold;
  const SettlingReport settled = tracker.finish(record.simulation.t_final);
  for (int i = 0; i < 3; ++i) {
    const DofSettling& d = settled.dof[i];
    m.convergence_time[i] = d.settling_time;
    m.censored[i] = d.censored;
    m.first_entry[i] = d.first_entry;
    m.tolerance_crossings[i] = d.crossings;
    m.fraction_in_band_after_T[i] = d.fraction_in_band_after;
    m.sup_abs_error_after_T[i] = d.sup_abs_error_after;
  }
  m.convergence_time_overall = settled.overall;
  m.converged = !settled.overall_censored;
  m.converged_within_T = settled.within_predefined_time;
  m.predefined_time = settling.predefined_time;
  m.steady_state_start = settling.window_start;
  m.peak_tau = writer.peak_tau();
  m.peak_tau_commanded = writer.peak_tau_commanded();
  m.tau_total_variation = writer.tau_total_variation();
  m.samples = writer.samples();
  if (m.duration > 0.0) m.chattering_index = m.tau_total_variation / m.duration;
  m.tau_high_frequency_fraction = writer.tau_high_frequency_fraction();
  if (layout.has(loop_state::held_tau))
    m.control_samples = static_cast<std::size_t>(layout.block(loop_state::sample_count).values(y)[0]);
  const Vec3 limits = loop.parts().actuator.limits();
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(limits[i]) && m.samples > 0)
      m.saturated_fraction[i] = static_cast<double>(writer.saturated_samples()[i]) / static_cast<double>(m.samples);
  const auto& windup = writer.windup();
  if (windup[0].index && m.samples > 0) {
    m.anti_windup_active_fraction = static_cast<double>(windup[0].active_samples) / static_cast<double>(m.samples);
    m.anti_windup_largest_correction = windup[0].largest;
  }
  if (windup[1].index && m.samples > 0) {
    m.estimate_freeze_active_fraction = static_cast<double>(windup[1].active_samples) / static_cast<double>(m.samples);
    m.estimate_freeze_largest_correction = windup[1].largest;
  }

  // A run that reached t_end with a metric that is not a number measured nothing: it failed.
  if (record.status == RunStatus::completed) {
    const std::string bad = non_finite_metrics(m);
    if (!bad.empty()) {
      record.status = RunStatus::failed;
      record.failure_reason = "the run reached t = " + format_real(record.simulation.t_final) +
                              " but its metrics are not finite (" + bad +
                              "): a value of the scenario is beyond what the model or the solver can represent";
    }
  }

  if (!out_dir.empty()) {
    // The summary first: until it is made nothing is in place, so a run folder is whole (summary.json
    // beside its time series) or holds nothing of the run.
    std::ostringstream summary;
    write_summary_json(summary, scenario, record);
    if (csv) csv->commit();
    if (errors) errors->commit();
    write_file_atomically(out_dir + "/summary.json", summary.str());
  }
  return record;
}

void write_summary_json(std::ostream& out, const Scenario& scenario, const RunRecord& record) {
  JsonWriter j(out);
  const auto& sim = record.simulation;
  const auto& m = record.metrics;
  j.begin_object();
  j.key("usvtrack_version").value(build::version);
  j.key("git_revision").value(build::git_revision);
  j.key("compiler").value(build::compiler);
  j.key("sundials_version").value(SUNDIALS_VERSION);
  j.key("plugins").begin_array();
  for (const auto& plugin : loaded_plugins()) j.value(plugin);
  j.end_array();
  j.key("controller").value(scenario.controller_name());
  j.key("status").value(to_string(record.status));
  if (!record.failure_reason.empty()) j.key("failure_reason").value(record.failure_reason);
  if (sim.failure) {
    j.key("failure").begin_object();
    j.key("integrator").value(sim.failure->integrator);
    j.key("code").value(static_cast<long>(sim.failure->code));
    j.key("flag").value(sim.failure->flag_name);
    j.key("message").value(sim.failure->message);
    j.key("time").value(sim.failure->time);
    j.key("state").array(sim.failure->state);
    j.end_object();
  }
  // Where the values came from: a config file (and how many keys it set), the command line, a summary.
  {
    const ValuesProvenance& p = scenario.values().provenance();
    j.key("config").begin_object();
    if (!p.summary_file.empty()) j.key("from_summary").value(p.summary_file);
    j.key("file");
    p.config_file.empty() ? j.null() : j.value(p.config_file);
    j.key("keys_from_file").value(static_cast<long>(p.keys_from_file));
    j.key("keys_from_command_line").value(static_cast<long>(p.keys_from_command_line));
    const std::string note = config_source_note(p);
    if (!note.empty()) j.key("note").value(note);
    j.end_object();
  }
  // Every resolved key (defaults included): `usvtrack run --from summary.json` reruns from it.
  j.key("scenario").begin_object();
  for (const auto& [key, value] : scenario.values().all()) j.key(key).value(value);
  j.end_object();
  j.key("input_files").begin_object();
  for (const auto& key : input_file_keys(scenario.values())) {
    const std::string& path = scenario.values().text(key);
    const FileChecksum sum = file_checksum(path);
    j.key(key).begin_object();
    j.key("path").value(path);
    j.key("sha256").value(sum.sha256);
    j.key("bytes").value(static_cast<long>(sum.bytes));
    j.end_object();
  }
  j.end_object();

  j.key("metrics").begin_object();
  write_metrics_json(j, m);
  j.end_object();

  // Where the run ended (t_final, or the last time the solver reached before a failure).
  {
    const StateLayout& layout = scenario.loop().layout();
    const double* y = sim.y_final.data();
    j.key("final_state").begin_object();
    j.key("t").value(sim.t_final);
    if (sim.y_final.size() == layout.size()) {
      const Vec3 eta = layout.block(loop_state::eta).vec3(y);
      j.key("eta");
      write_vec(j, eta);
      j.key("nu");
      write_vec(j, layout.block(loop_state::nu).vec3(y));
      if (record.final_reference) {  // else the reference failed there (the reason says so)
        j.key("eta_e");
        write_vec(j, eta - *record.final_reference);
      }
      j.key("controller_state").array(layout.block(loop_state::controller_state).values(y));
      const StateBlock& actuator = layout.block(loop_state::actuator_state);
      if (actuator.size > 0) j.key("actuator_state").array(actuator.values(y));
    }
    j.end_object();
  }

  j.key("events").begin_array();
  for (const auto& e : sim.events) {
    j.begin_object();
    j.key("name").value(e.name);
    j.key("t").value(e.time);
    if (e.direction != 0) j.key("direction").value(e.direction > 0 ? "rising" : "falling");
    j.end_object();
  }
  j.end_array();

  auto write_report = [&](const ParameterReport& report) {
    j.begin_object();
    for (const auto& p : report) {
      j.key(p.name);
      if (p.numbers.size() == 1)
        j.value(p.numbers[0]);
      else if (!p.numbers.empty())
        j.array(p.numbers);
      else
        j.value(p.text);
    }
    j.end_object();
  };
  j.key("controller_parameters");
  write_report(scenario.controller().parameters());
  j.key("actuator");
  write_report(scenario.actuator().report());

  const auto& st = sim.stats;
  const auto& opt = scenario.solver_options();
  j.key("solver").begin_object();
  const bool explicit_rk = opt.method == IntegrationMethod::rk4 || opt.method == IntegrationMethod::erk;
  j.key("integrator").value(opt.method == IntegrationMethod::rk4 ? "RK4" : explicit_rk ? "ARKODE ERK" : "CVODE");
  j.key("method").value(method_name(opt.method));
  if (opt.method == IntegrationMethod::erk) j.key("erk_pair").value(explicit_pair_name(opt.explicit_pair));
  j.key("rtol").value(opt.rtol);
  j.key("atol").value(opt.atol);
  j.key("max_step").value(opt.max_step);
  if (!explicit_rk) j.key("nonlinear_solver").value(nonlinear_solver_name(opt.nonlinear_solver));
  j.key("steps").value(st.steps);
  j.key("rhs_evals").value(st.rhs_evals);
  j.key("jacobian_rhs_evals").value(st.jacobian_rhs_evals);
  j.key("quadrature_rhs_evals").value(st.quadrature_rhs_evals);
  j.key("jacobian_evals").value(st.jacobian_evals);
  j.key("error_test_failures").value(st.error_test_failures);
  j.key("nonlinear_iterations").value(st.nonlinear_iterations);
  j.key("nonlinear_failures").value(st.nonlinear_failures);
  j.key("root_function_evals").value(st.root_function_evals);
  j.key("restarts").value(st.restarts);
  j.end_object();
  // The only entries that differ between two runs of the same scenario on the same build.
  j.key("timing").begin_object();
  j.key("wall_s").value(st.wall_s);
  j.end_object();
  // What the disturbance reports: the machine's part (a wave kernel's clone: AVX-512 fuses
  // multiply-adds, which can move the last bits of the loads, so summaries from machines of
  // different instruction sets may differ) and what it realised.
  const Diagnostics diagnostics = scenario.disturbance().diagnostics();
  j.key("host");
  write_diagnostics(j, diagnostics, Diagnostic::About::host);
  j.key("disturbance_diagnostics");
  write_diagnostics(j, diagnostics, Diagnostic::About::realisation);
  j.end_object();
}

}  // namespace usv
