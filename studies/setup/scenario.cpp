#include "usvtrack/studies/setup/scenario.hpp"

#include <algorithm>
#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/models/input_saturation.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"
#include "usvtrack/models/references.hpp"
#include "usvtrack/studies/setup/ini.hpp"

namespace usv {

namespace {

std::vector<ParameterSpec> base_specs() {
  std::vector<std::string> controllers = ControllerRegistry::instance().names();
  std::vector<std::string> disturbances = DisturbanceRegistry::instance().names();
  auto duration = real_param("simulation.duration", "50", "simulated time", "s");
  auto interval = real_param("simulation.output_interval", "0.01", "time-series sampling interval (0: ends only)", "s");
  auto tol = real_param("simulation.convergence_tolerance", "1e-3",
                        "|eta_e,i| below this counts as converged (m, m, rad)");
  auto max_bytes = real_param("output.max_bytes", "4e9",
                              "the most a run or a study may write (estimated before anything runs): above it the "
                              "command is refused, saying the size",
                              "bytes");
  auto errors_interval = real_param("output.errors_interval", "0.1",
                                    "spacing of the rows of errors.csv (a multiple of simulation.output_interval)", "s");
  auto hold = real_param("simulation.settling_hold", "",
                         "a DOF has settled at t_s only if it stays in the band to the end and the run goes on for "
                         "this long after t_s; empty: 5 s, or a fifth of the run when that is shorter",
                         "s");
  hold.optional = true;
  auto steady = real_param("simulation.steady_state_start", "",
                           "start of the window of the after-T figures (time in band, sup |eta_e|); empty: the "
                           "controller's predefined time T (none for a controller without T)",
                           "s");
  steady.optional = true;
  auto rtol = real_param("solver.rtol", "1e-7", "CVODE relative tolerance");
  auto atol = real_param("solver.atol", "1e-9", "CVODE absolute tolerance");
  auto max_step = real_param("solver.max_step", "0", "largest step (0: no limit)", "s");
  auto max_steps = int_param("solver.max_steps", "100000", "most steps between two outputs");
  auto max_order = int_param("solver.max_order", "0", "largest method order (0: the method's own)");
  auto rk4_step = real_param("solver.step", "0.001", "the rk4 step (ignored by bdf and adams)", "s");
  auto max_nonlin = int_param("solver.max_nonlinear_iterations", "3", "most Newton iterations per step attempt");
  auto max_conv_fails = int_param("solver.max_convergence_failures", "10",
                                  "most Newton failures in one step before CV_CONV_FAILURE");
  auto max_err_fails = int_param("solver.max_error_test_failures", "7",
                                 "most error-test failures in one step before CV_ERR_FAILURE");
  auto unc_scale = real_param("vessel.uncertainty_scale", "0.2", "relative amplitude of eq. (56)'s variations");
  auto limits = vec3_param("saturation.limits", "50,50,30", "tau_lim of eq. (60), per axis", "N, N, N m");
  auto lag = real_param("actuator.time_constant", "0",
                        "T_a of the thruster lag d tau_a/dt = (sat(tau_cmd) - tau_a) / T_a (0: no lag, tau_applied = "
                        "sat(tau_cmd))",
                        "s");
  auto rate = vec3_param("actuator.rate_limit", "", "largest |d tau_a/dt| per axis, on the thruster lag (empty: none)",
                         "N/s, N/s, N m/s");
  rate.optional = true;
  rate.components = limits.components = {"X", "Y", "N"};
  auto nu0 = vec3_param("initial.nu", "0,0,0", "nu(0) = [u, v, r]", "m/s, m/s, rad/s");
  nu0.components = {"u", "v", "r"};
  auto ref_scale = real_param("reference.scale", "0.2", "epicycle: overall scale (0.2 in eq. 55)", "m");
  auto ref_a1 = real_param("reference.a1", "20", "epicycle: main amplitude (20 in eq. 55)");
  auto ref_a2 = real_param("reference.a2", "1.2", "epicycle: second amplitude (1.2 in eq. 55)");
  auto ref_w1 = real_param("reference.w1", "6/50", "epicycle: main rate (6/50 in eq. 55)", "rad/s");
  auto ref_w2 = real_param("reference.w2", "30/50", "epicycle: second rate (30/50 in eq. 55)", "rad/s");
  auto radius = real_param("reference.radius", "5", "circle: radius", "m");
  auto speed = real_param("reference.speed", "0.5", "line: speed", "m/s");
  std::vector<ParameterSpec> specs{
      above(duration, 0.0),
      above(interval, 0.0, false),
      above(tol, 0.0),
      above(hold, 0.0, false),
      above(steady, 0.0, false),
      choice_param("solver.method", "bdf", {"bdf", "adams", "rk4"},
                   "CVODE linear multistep method (bdf, adams) or fixed-step Runge-Kutta 4 (rk4)"),
      above(rk4_step, 0.0),
      below(above(rtol, 0.0), 1.0),
      above(atol, 0.0),
      above(max_step, 0.0, false),
      above(max_steps, 1.0, false),
      below(above(max_order, 0.0, false), 12.0, false),
      below(above(max_nonlin, 1.0, false), 1000.0, false),
      below(above(max_conv_fails, 1.0, false), 1000.0, false),
      below(above(max_err_fails, 1.0, false), 1000.0, false),
      bool_param("solver.quadrature_error_control", "false",
                 "whether the integrals (IAE, ITAE, control energy) take part in CVODE's error test"),
      vec3_param("initial.eta", "-1,-2,-pi/6", "eta(0) = [x, y, psi]", "m, m, rad"),
      nu0,
      choice_param("vessel.model", "cybership2", {"cybership2"}, "vessel model, eqs. (1)-(5)"),
      choice_param("vessel.uncertainty", "eq56", {"eq56", "none"}, "parameter variations of the plant, eq. (56)"),
      above(unc_scale, 0.0, false),
      choice_param("reference.type", "epicycle", {"epicycle", "circle", "line"},
                   "reference trajectory: eq. (55) (epicycle), a circle or a straight line"),
      above(ref_scale, 0.0), above(ref_a1, 0.0), above(ref_a2, 0.0, false), above(ref_w1, 0.0),
      above(ref_w2, 0.0, false),
      real_param("reference.center_x", "0", "circle: centre x", "m"),
      real_param("reference.center_y", "0", "circle: centre y", "m"),
      above(radius, 0.0),
      real_param("reference.omega", "0.1", "circle: angular rate, sign = direction", "rad/s"),
      real_param("reference.phase", "0", "circle: initial angle", "rad"),
      real_param("reference.x0", "0", "line: start x", "m"),
      real_param("reference.y0", "0", "line: start y", "m"),
      real_param("reference.heading", "0", "line: heading", "rad"),
      speed,
      choice_param("disturbance.type", "sinusoid", disturbances, "external load model"),
      bool_param("saturation.enabled", "false", "limit the commanded tau to saturation.limits (eq. 60)"),
      choice_param("saturation.model", "smooth", {"smooth", "clip"},
                   "smooth: tau_lim tanh(tau / tau_lim), eq. (60); clip: a hard clip to [-tau_lim, tau_lim]"),
      above(limits, 0.0),
      above(lag, 0.0, false),
      above(rate, 0.0),
      choice_param("controller.name", "pt-ntsmc", controllers, "control law"),
      bool_param("output.timeseries", "true", "write timeseries.csv"),
      above(max_bytes, 0.0),
      bool_param("output.errors", "false",
                 "write errors.csv (t and the tracking errors, every output.errors_interval): the error envelope of "
                 "a Monte Carlo study is drawn from them (montecarlo turns it on)"),
      used_when(above(errors_interval, 0.0), "errors", {"true"}),
  };
  // Keys that have an effect only with some value of another key of their section.
  const std::vector<std::string> cvode{"bdf", "adams"};
  const std::vector<std::pair<std::vector<std::string>, std::pair<std::string, std::vector<std::string>>>> conditions{
      {{"reference.scale", "reference.a1", "reference.a2", "reference.w1", "reference.w2"}, {"type", {"epicycle"}}},
      {{"reference.center_x", "reference.center_y", "reference.radius", "reference.omega", "reference.phase"},
       {"type", {"circle"}}},
      {{"reference.x0", "reference.y0", "reference.heading", "reference.speed"}, {"type", {"line"}}},
      {{"saturation.limits", "saturation.model"}, {"enabled", {"true"}}},
      {{"vessel.uncertainty_scale"}, {"uncertainty", {"eq56"}}},
      {{"solver.step"}, {"method", {"rk4"}}},
      {{"solver.rtol", "solver.atol", "solver.max_step", "solver.max_steps", "solver.max_order",
        "solver.max_nonlinear_iterations", "solver.max_convergence_failures", "solver.max_error_test_failures",
        "solver.quadrature_error_control"},
       {"method", cvode}},
  };
  for (auto& spec : specs)
    for (const auto& [keys, condition] : conditions)
      if (std::find(keys.begin(), keys.end(), spec.key) != keys.end())
        used_when(spec, condition.first, condition.second);
  return specs;
}

std::unique_ptr<Reference> make_reference(const ParameterValues& v) {
  const std::string& type = v.text("reference.type");
  try {
    if (type == "circle")
      return std::make_unique<CircleReference>(v.real("reference.center_x"), v.real("reference.center_y"),
                                               v.real("reference.radius"), v.real("reference.omega"),
                                               v.real("reference.phase"));
    if (type == "line")
      return std::make_unique<StraightLineReference>(v.real("reference.x0"), v.real("reference.y0"),
                                                     v.real("reference.heading"), v.real("reference.speed"));
    return std::make_unique<EpicycleReference>(v.real("reference.scale"), v.real("reference.a1"),
                                               v.real("reference.a2"), v.real("reference.w1"), v.real("reference.w2"));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("reference (type ") + type + "): " + e.what());
  }
}

std::unique_ptr<Actuator> make_actuator(const ParameterValues& v) {
  const bool saturated = v.boolean("saturation.enabled");
  const SaturationShape shape = v.text("saturation.model") == "clip" ? SaturationShape::clip : SaturationShape::smooth;
  const double lag = v.real("actuator.time_constant");
  if (lag == 0.0) {
    if (v.is_set("actuator.rate_limit"))
      throw ConfigError("key 'actuator.rate_limit' acts on the thruster lag, which actuator.time_constant = 0 turns "
                        "off; allowed: actuator.time_constant > 0 with it, or no rate limit");
    if (!saturated) return std::make_unique<IdealActuator>();
    return std::make_unique<InputSaturation>(shape, v.vec3("saturation.limits"));
  }
  ThrusterDynamicsParameters p;
  if (saturated) {
    p.saturation = shape;
    p.limits = v.vec3("saturation.limits");
  }
  p.time_constant = lag;
  if (v.is_set("actuator.rate_limit")) p.rate_limit = v.vec3("actuator.rate_limit");
  return std::make_unique<ThrusterDynamics>(p);
}

}  // namespace

ParameterSchema scenario_schema() {
  ParameterSchema schema;
  schema.add_all(base_specs());
  schema.add_all(ControllerRegistry::instance().all_parameter_specs());
  schema.add_all(DisturbanceRegistry::instance().all_parameter_specs());
  return schema;
}

std::string override_key(const std::string& item) { return item.substr(0, item.find('=')); }

const std::string* find_override(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& item : overrides)
    if (override_key(item) == key) return &item;
  return nullptr;
}

std::optional<std::string> why_unused(const ParameterSchema& schema, const ParameterValues& values,
                                      const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return std::nullopt;
  const std::string section = key.substr(0, dot);
  const std::string& controller = values.text("controller.name");
  const std::string& disturbance = values.text("disturbance.type");
  if (ControllerRegistry::instance().find(section) && section != controller)
    return "it belongs to section [" + section + "], the controller " + section + ", and this run uses controller " +
           controller;
  if (DisturbanceRegistry::instance().find(section) && section != disturbance)
    return "it belongs to section [" + section + "], the disturbance " + section +
           ", and this run uses disturbance.type = " + disturbance;
  const ParameterSpec* spec = schema.find(key);
  if (!spec || spec->used_when.empty()) return std::nullopt;
  const std::string condition = section + "." + spec->used_when;
  const ParameterSpec* on = schema.find(condition);
  const std::string& now = values.text(condition);
  for (const auto& allowed : spec->used_when_values) {
    if (on && on->kind == ValueKind::boolean) {
      const auto a = parse_bool(now), b = parse_bool(allowed);
      if (a && b && *a == *b) return std::nullopt;
    } else if (now == allowed) {
      return std::nullopt;
    }
  }
  std::string wanted;
  for (const auto& allowed : spec->used_when_values)
    wanted += (wanted.empty() ? "" : " or ") + (allowed.empty() ? std::string("unset") : allowed);
  return "it acts only with " + condition + " = " + wanted + ", and this run has " + condition + " = " +
         (now.empty() ? std::string("(unset)") : "'" + printable(now) + "'");
}

void OverrideUse::add(const std::string& item, const std::string& origin) {
  const std::string key = override_key(item);
  for (const auto& e : entries_)
    if (e.key == key) return;
  entries_.push_back({key, item, origin, "", false});
}

void OverrideUse::record(const ParameterSchema& schema, const ParameterValues& values) {
  for (auto& e : entries_) {
    if (e.used) continue;
    if (auto reason = why_unused(schema, values, e.key)) e.reason = *reason;
    else e.used = true;
  }
}

void OverrideUse::refuse_unused() const {
  for (const auto& e : entries_)
    if (!e.used)
      throw ConfigError(e.origin + " '" + printable(e.item) + "': key '" + printable(e.key) + "' has no effect: " +
                        e.reason + "; allowed: keys that act on the run (a config file may keep the others, an "
                        "explicit value may not)");
}

void refuse_unused_overrides(const ParameterSchema& schema, const ParameterValues& values,
                             const std::vector<std::string>& overrides, const std::string& origin) {
  OverrideUse use;
  for (const auto& item : overrides) use.add(item, origin);
  use.record(schema, values);
  use.refuse_unused();
}

ParameterValues load_scenario_values(const std::string& config_path, const std::vector<std::string>& overrides) {
  return ScenarioSource(config_path).resolve(overrides);
}

ScenarioSource::ScenarioSource(const std::string& config_path) : config_path_(config_path), schema_(scenario_schema()) {
  if (!config_path.empty()) ini_ = read_ini_file(config_path);
}

ParameterValues ScenarioSource::resolve(const std::vector<std::string>& overrides) const {
  IniContents ini = ini_;
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set '" + printable(item) + "': expected key=value, for example --set pt-ntsmc.predefined_time=2");
    const std::string key = item.substr(0, eq);
    ini.values[key] = item.substr(eq + 1);
    ini.origins[key] = "--set " + printable(key);
  }
  ParameterValues values = ParameterValues::resolve(schema_, ini.values, ini.origins);
  ValuesProvenance provenance;
  provenance.config_file = config_path_;
  provenance.keys_from_file = ini_.values.size();
  provenance.keys_from_command_line = overrides.size();
  values.set_provenance(provenance);
  return values;
}

std::string config_source_note(const ParameterValues& values) {
  return values.provenance().summary_file.empty() ? config_source_note(values.provenance()) : std::string();
}

std::string config_source_note(const ValuesProvenance& p) {
  if (p.config_file.empty())
    return "no config file (--config): every key takes its default (usvtrack keys lists them) unless given with --set";
  if (p.keys_from_file == 0)
    return "the config file '" + printable(p.config_file, 400) +
           "' sets no key: every key takes its default (usvtrack keys lists them) unless given with --set";
  return "";
}

Scenario::Scenario(const ParameterValues& values) : values_(values) {
  const auto& v = values_;
  controller_name_ = v.text("controller.name");
  eta0_ = v.vec3("initial.eta");
  nu0_ = v.vec3("initial.nu");
  span_.t0 = 0.0;
  span_.t_final = v.real("simulation.duration");
  span_.output_interval = v.real("simulation.output_interval");
  solver_.method = v.text("solver.method") == "adams" ? IntegrationMethod::adams : IntegrationMethod::bdf;
  if (v.text("solver.method") == "rk4") solver_.method = IntegrationMethod::rk4;
  solver_.fixed_step = v.real("solver.step");
  solver_.rtol = v.real("solver.rtol");
  solver_.atol = v.real("solver.atol");
  solver_.max_step = v.real("solver.max_step");
  solver_.max_steps = v.integer("solver.max_steps");
  solver_.max_order = static_cast<int>(v.integer("solver.max_order"));
  solver_.quadrature_error_control = v.boolean("solver.quadrature_error_control");
  solver_.max_nonlinear_iterations = static_cast<int>(v.integer("solver.max_nonlinear_iterations"));
  solver_.max_convergence_failures = static_cast<int>(v.integer("solver.max_convergence_failures"));
  solver_.max_error_test_failures = static_cast<int>(v.integer("solver.max_error_test_failures"));

  ParameterVariation variation;
  variation.enabled = v.text("vessel.uncertainty") == "eq56";
  variation.scale = v.real("vessel.uncertainty_scale");
  plant_ = std::make_unique<CybershipII>(CybershipParameters{}, variation);
  nominal_ = std::make_unique<CybershipII>(CybershipParameters{});
  reference_ = make_reference(v);

  const std::string& dist = v.text("disturbance.type");
  const auto* factory = DisturbanceRegistry::instance().find(dist);
  if (!factory) throw ConfigError("unknown disturbance type '" + dist + "'");
  disturbance_ = factory->create(ParameterView(v, dist + "."));

  actuator_ = make_actuator(v);
  settling_.t0 = span_.t0;
  settling_.hold = v.optional_real("simulation.settling_hold").value_or(std::min(5.0, 0.2 * (span_.t_final - span_.t0)));
  settling_.window_start = v.optional_real("simulation.steady_state_start");

  ControllerSetup setup{*nominal_, *reference_, span_.t0, eta0_, nu0_};
  controller_ = make_controller(controller_name_, setup, v);
  for (const auto& e : controller_->time_events())
    if (e.name == "predefined_time") settling_.predefined_time = e.time;
  if (!settling_.window_start) settling_.window_start = settling_.predefined_time;

  ClosedLoopOptions options;
  options.convergence_tolerance = Vec3::Constant(v.real("simulation.convergence_tolerance"));
  loop_ = std::make_unique<ClosedLoop>(
      ClosedLoopParts{*plant_, *disturbance_, *reference_, *actuator_, *controller_}, options);
}

}  // namespace usv
