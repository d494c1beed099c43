#include "usvtrack/studies/setup/scenario.hpp"

#include <algorithm>
#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/models/input_saturation.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"
#include "usvtrack/studies/setup/ini.hpp"

namespace usv {

namespace {

// The most output samples of a run: at about 1 us a sample, 1e12 is days of sampling alone.
constexpr double max_output_intervals = 1e12;

std::vector<ParameterSpec> base_specs() {
  std::vector<std::string> controllers = ControllerRegistry::instance().names();
  std::vector<std::string> disturbances = DisturbanceRegistry::instance().names();
  // A run shorter than 1e-12 s ends where it starts: the integrator takes a time within its rounding
  // of t0 for t0 itself (integrators/simulator.cpp), and the run reported 0 s as completed.
  auto duration = real_param("simulation.duration", "50",
                             "simulated time; at least 1e-12 s, below which the run would end where it starts", "s");
  auto interval = real_param("simulation.output_interval", "0.01",
                             "time-series sampling interval (0: ends only); at most 1e12 intervals per run, each "
                             "sample costing a controller evaluation (1e-300 sampled for ever)",
                             "s");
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
  auto rtol = real_param("solver.rtol", "1e-7", "relative tolerance (bdf, adams, erk)");
  auto atol = real_param("solver.atol", "1e-9", "absolute tolerance (bdf, adams, erk)");
  auto max_step = real_param("solver.max_step", "0", "largest step (0: no limit)", "s");
  auto max_steps = int_param("solver.max_steps", "100000", "most steps between two outputs");
  auto max_order = int_param("solver.max_order", "0",
                             "largest method order (0: the method's own): up to 5 with bdf, 12 with adams");
  auto rk4_step = real_param("solver.step", "0.001", "the rk4 step (the adaptive methods ignore it)", "s");
  auto max_nonlin = int_param("solver.max_nonlinear_iterations", "3", "most Newton iterations per step attempt");
  auto max_conv_fails = int_param("solver.max_convergence_failures", "10",
                                  "most Newton failures in one step before CV_CONV_FAILURE");
  auto max_err_fails = int_param("solver.max_error_test_failures", "7",
                                 "most error-test failures in one step before CV_ERR_FAILURE");
  auto anderson = int_param("solver.anderson_depth", "0",
                            "fixed_point only: iterates kept by Anderson acceleration (0: plain fixed-point iteration)");
  auto limits = vec3_param("saturation.limits", "50,50,30", "tau_lim of eq. (60), per axis", "N, N, N m");
  // Below 1e-6 s a lag is no model of a thruster (the vessel's own time scales are above 0.1 s) and
  // more than the solver can resolve: with T_a = 1e-7 s CVODE failed its error test on section 5.1,
  // at 1e-300 its Jacobian; 1e-6 s took 1e6 steps for 5 s of it, 1e-4 s 12000.
  auto lag = real_param("actuator.time_constant", "0",
                        "T_a of the thruster lag d tau_a/dt = (sat(tau_cmd) - tau_a) / T_a (0: no lag, tau_applied = "
                        "sat(tau_cmd)); a lag is at least 1e-6 s, below which it is no thruster's and more than the "
                        "solver can resolve (1e-7 s fails on section 5.1)",
                        "s");
  auto rate = vec3_param("actuator.rate_limit", "", "largest |d tau_a/dt| per axis, on the thruster lag (empty: none)",
                         "N/s, N/s, N m/s");
  rate.optional = true;
  rate.components = limits.components = {"X", "Y", "N"};
  auto nu0 = vec3_param("initial.nu", "0,0,0", "nu(0) = [u, v, r]", "m/s, m/s, rad/s");
  nu0.components = {"u", "v", "r"};
  std::vector<ParameterSpec> specs{
      above(duration, 1e-12, false),
      above(interval, 0.0, false),
      above(tol, 0.0),
      above(hold, 0.0, false),
      above(steady, 0.0, false),
      choice_param("solver.method", "bdf", method_names(),
                   "CVODE linear multistep method (bdf, adams), fixed-step Runge-Kutta 4 (rk4) or ARKODE's adaptive "
                   "explicit Runge-Kutta pair solver.erk_pair (erk)"),
      choice_param("solver.erk_pair", "dormand_prince_5", explicit_pair_names(),
                   "the embedded pair of erk, by the order of its step: Bogacki-Shampine 3(2), Dormand-Prince 5(4), "
                   "Fehlberg 8(7)"),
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
      choice_param("solver.nonlinear_solver", "newton", {"newton", "fixed_point"},
                   "CVODE's iteration for each step: newton (dense difference-quotient Jacobian) or fixed_point "
                   "(no Jacobian; for adams on a non-stiff problem; measured no faster on the paper's scenarios)"),
      used_when(below(above(anderson, 0.0, false), 20.0, false), "nonlinear_solver", {"fixed_point"}),
      vec3_param("initial.eta", "-1,-2,-pi/6", "eta(0) = [x, y, psi]", "m, m, rad"),
      nu0,
  };
  // The vessel and the reference: a selector key naming a registered type, then the keys of
  // every type (each acting only with its own), in registration order.
  const auto& vessels = VesselRegistry::instance();
  specs.push_back(choice_param("vessel.model", "cybership2", vessels.names_in_registration_order(),
                               "vessel model, eqs. (1)-(5)"));
  for (auto& spec : vessels.all_parameter_specs()) specs.push_back(std::move(spec));
  const auto& references = ReferenceRegistry::instance();
  specs.push_back(choice_param("reference.type", "epicycle", references.names_in_registration_order(),
                               "reference trajectory: eq. (55) (epicycle), a circle or a straight line"));
  for (auto& spec : references.all_parameter_specs()) specs.push_back(std::move(spec));
  std::vector<ParameterSpec> rest{
      choice_param("disturbance.type", "sinusoid", disturbances, "external load model"),
      bool_param("saturation.enabled", "false", "limit the commanded tau to saturation.limits (eq. 60)"),
      choice_param("saturation.model", "smooth", {"smooth", "clip"},
                   "smooth: tau_lim tanh(tau / tau_lim), eq. (60); clip: a hard clip to [-tau_lim, tau_lim]"),
      above(limits, 0.0),
      also_allowing(above(lag, 1e-6, false), 0.0),
      used_when(above(rate, 0.0), {{unless("time_constant", {"0"})}}),
      choice_param("controller.name", "pt-ntsmc", controllers, "control law"),
      bool_param("output.timeseries", "true", "write timeseries.csv"),
      above(max_bytes, 0.0),
      bool_param("output.errors", "false",
                 "write errors.csv (t and the tracking errors, every output.errors_interval): the error envelope of "
                 "a Monte Carlo study is drawn from them (montecarlo turns it on)"),
      used_when(above(errors_interval, 0.0), "errors", {"true"}),
  };
  for (auto& spec : rest) specs.push_back(std::move(spec));
  // Keys that have an effect only with some value of another key of their section.
  const std::vector<std::string> cvode{"bdf", "adams"};
  const std::vector<std::string> adaptive = adaptive_method_names();
  const std::vector<std::pair<std::vector<std::string>, std::pair<std::string, std::vector<std::string>>>> conditions{
      {{"saturation.limits", "saturation.model"}, {"enabled", {"true"}}},
      {{"solver.step"}, {"method", {"rk4"}}},
      {{"solver.erk_pair"}, {"method", {"erk"}}},
      {{"solver.rtol", "solver.atol", "solver.max_step", "solver.max_steps", "solver.max_error_test_failures",
        "solver.quadrature_error_control"},
       {"method", adaptive}},
      {{"solver.max_order", "solver.max_nonlinear_iterations", "solver.max_convergence_failures",
        "solver.nonlinear_solver"},
       {"method", cvode}},
  };
  for (auto& spec : specs)
    for (const auto& [keys, condition] : conditions)
      if (std::find(keys.begin(), keys.end(), spec.key) != keys.end())
        used_when(spec, condition.first, condition.second);
  return specs;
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

// The run properties a key may act through (core/parameters.hpp, run_property), in the keys
// make_actuator() builds the actuators from: limits with saturation.enabled (the thrusters take
// them too), a lag with actuator.time_constant.
const RunPropertyDefinitions& run_properties() {
  static const RunPropertyDefinitions properties{
      {run_property::actuator_limits, {{when("saturation.enabled", {"true"})}}},
      {run_property::actuator_lag, {{unless("actuator.time_constant", {"0"})}}},
  };
  return properties;
}

}  // namespace

ParameterSchema scenario_schema() {
  std::vector<ParameterSpec> specs = base_specs();
  for (auto& spec : ControllerRegistry::instance().all_parameter_specs()) specs.push_back(std::move(spec));
  for (auto& spec : DisturbanceRegistry::instance().all_parameter_specs()) specs.push_back(std::move(spec));
  resolve_conditions(specs, run_properties());
  ParameterSchema schema;
  schema.add_all(specs);
  return schema;
}

std::string override_key(const std::string& item) { return item.substr(0, item.find('=')); }

const std::string* find_override(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& item : overrides)
    if (override_key(item) == key) return &item;
  return nullptr;
}

ParameterValues load_scenario_values(const std::string& config_path, const std::vector<std::string>& overrides,
                                     const OverrideOrigins& origins) {
  return ScenarioSource(config_path).resolve(overrides, origins);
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
  // Even without a time series every sample is evaluated (the peak and variation of tau): a grid of
  // 1e300 samples would run for ever.
  if (span_.output_interval > 0.0 && (span_.t_final - span_.t0) / span_.output_interval > max_output_intervals)
    throw ConfigError("key 'simulation.output_interval' = " + v.text("simulation.output_interval") + " makes " +
                      format_real((span_.t_final - span_.t0) / span_.output_interval) +
                      " output samples of simulation.duration = " + v.text("simulation.duration") +
                      " s; allowed: at most 1e12 (a longer interval, a shorter run, or 0 for the ends only)");
  solver_.method = method_from_name(v.text("solver.method")).value();  // a checked choice
  solver_.explicit_pair = explicit_pair_from_name(v.text("solver.erk_pair")).value();  // a checked choice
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
  solver_.nonlinear_solver =
      v.text("solver.nonlinear_solver") == "fixed_point" ? NonlinearSolver::fixed_point : NonlinearSolver::newton;
  solver_.anderson_depth = static_cast<int>(v.integer("solver.anderson_depth"));
  // CVODE allocates BDF for order 5 at most and Adams for 12: a larger maximum fails every run.
  if (solver_.method == IntegrationMethod::bdf && solver_.max_order > 5)
    throw ConfigError("key 'solver.max_order' = " + v.text("solver.max_order") +
                      " is above the largest order of bdf, 5; allowed: 0 (the method's own) to 5 with "
                      "solver.method = bdf, to 12 with adams");

  VesselModels vessel = make_vessel(v.text("vessel.model"), v);
  plant_ = std::move(vessel.plant);
  nominal_ = std::move(vessel.nominal);
  reference_ = make_reference(v.text("reference.type"), v);
  disturbance_ = make_disturbance(v.text("disturbance.type"), v);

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
