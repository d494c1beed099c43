#include "usvtrack/studies/setup/scenario.hpp"

#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/disturbance_sum.hpp"
#include "usvtrack/core/relative_velocity.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/vessel_registry.hpp"
#include "usvtrack/studies/setup/ini.hpp"

namespace usv {

namespace {

// The scenario's own sections (scenario_settings.hpp) around the selector keys of the registered
// kinds: the vessel and the reference, each followed by the keys of every type (each acting only
// with its own, in registration order), the disturbance and the controller.
std::vector<ParameterSpec> base_specs() {
  std::vector<ParameterSpec> specs;
  const auto add = [&specs](std::vector<ParameterSpec> more) {
    for (auto& spec : more) specs.push_back(std::move(spec));
  };
  add(parameter_specs<SimulationSettings>(scenario_section::simulation));
  add(parameter_specs<SolverOptions>(scenario_section::solver));
  add(parameter_specs<InitialState>(scenario_section::initial));
  const auto& vessels = VesselRegistry::instance();
  specs.push_back(choice_param("vessel.model", "cybership2", vessels.names_in_registration_order(),
                               "vessel model, eqs. (1)-(5)"));
  add(vessels.all_parameter_specs());
  const auto& references = ReferenceRegistry::instance();
  specs.push_back(choice_param("reference.type", "epicycle", references.names_in_registration_order(),
                               "reference trajectory: eq. (55) (epicycle), a circle or a straight line"));
  add(references.all_parameter_specs());
  specs.push_back(
      choice_param("disturbance.type", "sinusoid", DisturbanceRegistry::instance().names(), "external load model"));
  add(parameter_specs<CurrentParameters>(scenario_section::current));
  add(parameter_specs<WindParameters>(scenario_section::wind));
  add(parameter_specs<SaturationSettings>(scenario_section::saturation));
  add(parameter_specs<ActuatorSettings>(scenario_section::actuator));
  specs.push_back(choice_param("controller.name", "pt-ntsmc", ControllerRegistry::instance().names(), "control law"));
  add(parameter_specs<SampledControlSettings>(scenario_section::controller));
  add(parameter_specs<SensorSettings>(scenario_section::sensor));
  add(parameter_specs<EstimatorSettings>(scenario_section::estimator));
  add(parameter_specs<OutputSettings>(scenario_section::output));
  return specs;
}

// The run properties a key may act through (core/parameters.hpp, run_property), in the keys
// make_actuator() builds the actuators from: limits with saturation.enabled (the thrusters take
// them too), a lag with actuator.time_constant.
const RunPropertyDefinitions& run_properties() {
  static const RunPropertyDefinitions properties{
      {run_property::actuator_limits, {{when("saturation.enabled", {"true"})}, {when("actuator.model", {"thrusters"})}}},
      {run_property::actuator_lag, {{unless("actuator.time_constant", {"0"})}}},
  };
  return properties;
}

}  // namespace

std::optional<double> settling_bound(const Controller& controller) {
  std::optional<double> bound;
  std::string first;
  for (const auto& e : controller.time_events()) {
    if (e.role != EventRole::settling_bound) continue;
    if (bound)
      throw std::runtime_error("time_events() declares two settling bounds ('" + printable(first) + "' and '" +
                               printable(e.name) + "'); allowed: at most one event with the role settling_bound");
    bound = e.time;
    first = e.name;
  }
  return bound;
}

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

Scenario::Scenario(const ParameterValues& values) : values_(values), settings_(read_scenario_settings(values_)) {
  const auto& v = values_;
  controller_name_ = v.text("controller.name");
  span_ = settings_.simulation.span();

  VesselModels vessel = make_vessel(v.text("vessel.model"), v);
  plant_ = std::move(vessel.plant);
  nominal_ = std::move(vessel.nominal);
  reference_ = make_reference(v.text("reference.type"), v);
  disturbance_ = make_disturbance(v.text("disturbance.type"), v);
  add_environment();

  actuator_ = make_actuator(settings_.saturation, settings_.actuator);
  settling_.t0 = span_.t0;
  settling_.hold = settings_.simulation.hold();
  settling_.window_start = settings_.simulation.steady_state_start;

  ControllerSetup setup{*nominal_, *reference_, span_.t0, eta0(), nu0()};
  controller_ = make_controller(controller_name_, setup, v);
  settling_.predefined_time = settling_bound(*controller_);
  if (!settling_.window_start) settling_.window_start = settling_.predefined_time;

  ClosedLoopOptions options;
  // The relative band needs the reference at t0, and is asked of it only when it is given.
  options.convergence_tolerance =
      settings_.simulation.convergence_relative
          ? settings_.simulation.band(eta0() - reference_->at(span_.t0).position)
          : settings_.simulation.convergence_tolerance;
  options.sampling = settings_.control.loop_options();
  options.noise = settings_.sensor.loop_options();
  if (settings_.estimator.type == EstimatorType::passive)
    estimator_ = std::make_unique<PassiveObserver>(*nominal_, settings_.estimator.passive);
  options.estimator = estimator_.get();
  loop_ = std::make_unique<ClosedLoop>(
      ClosedLoopParts{*plant_, *disturbance_, *reference_, *actuator_, *controller_, current_.get()}, options);
}

// The current and the wind, when the config asks for them; without either the disturbance and the
// kinetics are disturbance.type's and eq. (1)'s as they stand (the same run to the bit).
void Scenario::add_environment() {
  current_ = make_current(settings_.current);
  const bool wind = settings_.wind.speed != 0.0;
  if (!current_ && !wind) return;
  if (current_) {
    RelativeVelocityTerms probe;
    if (!plant_->relative_velocity_terms(0.0, Vec3::Zero(), Vec3::Zero(), probe))
      throw ConfigError("key 'ocean_current.model' = " + values_.text("ocean_current.model") + ": the vessel model '" +
                        values_.text("vessel.model") +
                        "' does not give its kinetics in the relative velocity (VesselModel::relative_velocity_terms); "
                        "allowed: ocean_current.model = none for it, or a vessel model that does (cybership2)");
  }
  std::vector<std::unique_ptr<Disturbance>> parts;
  parts.push_back(std::move(disturbance_));
  if (wind) parts.push_back(std::make_unique<WindDisturbance>(settings_.wind));
  if (current_) parts.push_back(std::make_unique<CurrentSignals>(*plant_, *current_));
  disturbance_ = std::make_unique<DisturbanceSum>(std::move(parts));
}

}  // namespace usv
