#include "usvtrack/studies/setup/scenario_settings.hpp"

#include <algorithm>
#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/thruster_actuator.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"
#include "usvtrack/models/thruster_layout.hpp"

namespace usv {

void SimulationSettings::check(const std::string& prefix) const {
  if (output_interval > 0.0 && duration / output_interval > max_output_intervals)
    throw ConfigError("key '" + prefix + "output_interval' = " + format_real(output_interval) + " makes " +
                      format_real(duration / output_interval) + " output samples of " + prefix +
                      "duration = " + format_real(duration) +
                      " s; allowed: at most 1e12 (a longer interval, a shorter run, or 0 for the ends only)");
}

Vec3 SimulationSettings::band(const Vec3& e0) const {
  if (!convergence_relative) return convergence_tolerance;
  return convergence_tolerance.cwiseMax(*convergence_relative * e0.cwiseAbs());
}

double SimulationSettings::hold() const { return settling_hold.value_or(std::min(5.0, 0.2 * duration)); }

void ActuatorSettings::check(const std::string& prefix) const {
  if (model == ActuatorModel::thrusters && !thrusters)
    throw ConfigError("key '" + prefix + "model' = thrusters needs the layout: set " + prefix +
                      "thrusters to a thruster layout file (CSV, docs/THRUSTERS.md)");
  if (model == ActuatorModel::axes && time_constant == 0.0 && rate_limit)
    throw ConfigError("key '" + prefix + "rate_limit' acts on the thruster lag, which " + prefix +
                      "time_constant = 0 turns off; allowed: " + prefix + "time_constant > 0 with it, or no rate limit");
}

void SampledControlSettings::check(const std::string& prefix) const {
  if (sample_period == 0.0 && delay > 0.0)
    throw ConfigError("key '" + prefix + "delay' = " + format_real(delay) + " delays the samples of a sampled law, but " +
                      prefix + "sample_period = 0 makes the law continuous; allowed: " + prefix +
                      "sample_period > 0 with it, or delay = 0");
  if (delay > sample_period)
    throw ConfigError("key '" + prefix + "delay' = " + format_real(delay) + " is longer than " + prefix +
                      "sample_period = " + format_real(sample_period) + "; allowed: 0 <= delay <= sample_period");
}

ScenarioSettings read_scenario_settings(const ParameterValues& values) {
  ScenarioSettings s;
  s.simulation = read_parameters<SimulationSettings>(values, scenario_section::simulation);
  s.solver = read_parameters<SolverOptions>(values, scenario_section::solver);
  s.initial = read_parameters<InitialState>(values, scenario_section::initial);
  s.saturation = read_parameters<SaturationSettings>(values, scenario_section::saturation);
  s.actuator = read_parameters<ActuatorSettings>(values, scenario_section::actuator);
  s.output = read_parameters<OutputSettings>(values, scenario_section::output);
  s.control = read_parameters<SampledControlSettings>(values, scenario_section::controller);
  s.sensor = read_parameters<SensorSettings>(values, scenario_section::sensor);
  s.estimator = read_parameters<EstimatorSettings>(values, scenario_section::estimator);
  s.current = read_parameters<CurrentParameters>(values, scenario_section::current);
  s.wind = read_parameters<WindParameters>(values, scenario_section::wind);
  return s;
}

ScenarioValues& set_scenario_settings(ScenarioValues& values, const ScenarioSettings& s) {
  return values.set(scenario_section::simulation, s.simulation)
      .set(scenario_section::solver, s.solver)
      .set(scenario_section::initial, s.initial)
      .set(scenario_section::saturation, s.saturation)
      .set(scenario_section::actuator, s.actuator)
      .set(scenario_section::output, s.output)
      .set(scenario_section::controller, s.control)
      .set(scenario_section::sensor, s.sensor)
      .set(scenario_section::estimator, s.estimator)
      .set(scenario_section::current, s.current)
      .set(scenario_section::wind, s.wind);
}

std::unique_ptr<Actuator> make_actuator(const SaturationSettings& saturation, const ActuatorSettings& actuator) {
  if (actuator.model == ActuatorModel::thrusters) {
    if (saturation.enabled)
      throw ConfigError("key 'saturation.enabled' = true limits tau per axis, which actuator.model = thrusters "
                        "replaces (each thruster has its limits in actuator.thrusters); allowed: saturation.enabled = "
                        "false with thrusters, or actuator.model = axes");
    ThrusterLayout layout = read_thruster_layout(*actuator.thrusters);
    if (actuator.time_constant == 0.0)
      for (const Thruster& th : layout)
        if (std::isfinite(th.force_rate) || std::isfinite(th.angle_rate))
          throw ConfigError("thruster layout '" + printable(*actuator.thrusters, 400) + "': thruster '" + th.name +
                            "' has a rate limit, which acts on the thruster lag that actuator.time_constant = 0 turns "
                            "off; allowed: actuator.time_constant > 0 with it, or empty force_rate and angle_rate");
    return std::make_unique<ThrusterActuator>(ThrustAllocation(std::move(layout), actuator.axis_weights),
                                              actuator.time_constant);
  }
  if (actuator.time_constant == 0.0) {
    if (!saturation.enabled) return std::make_unique<IdealActuator>();
    return std::make_unique<InputSaturation>(saturation.model, saturation.limits);
  }
  ThrusterDynamicsParameters p;
  if (saturation.enabled) {
    p.saturation = saturation.model;
    p.limits = saturation.limits;
  }
  p.time_constant = actuator.time_constant;
  if (actuator.rate_limit) p.rate_limit = *actuator.rate_limit;
  return std::make_unique<ThrusterDynamics>(p);
}

}  // namespace usv
