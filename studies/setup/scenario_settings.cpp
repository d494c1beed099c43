#include "usvtrack/studies/setup/scenario_settings.hpp"

#include <algorithm>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/thruster_dynamics.hpp"

namespace usv {

void SimulationSettings::check(const std::string& prefix) const {
  if (output_interval > 0.0 && duration / output_interval > max_output_intervals)
    throw ConfigError("key '" + prefix + "output_interval' = " + format_real(output_interval) + " makes " +
                      format_real(duration / output_interval) + " output samples of " + prefix +
                      "duration = " + format_real(duration) +
                      " s; allowed: at most 1e12 (a longer interval, a shorter run, or 0 for the ends only)");
}

double SimulationSettings::hold() const { return settling_hold.value_or(std::min(5.0, 0.2 * duration)); }

void ActuatorSettings::check(const std::string& prefix) const {
  if (time_constant == 0.0 && rate_limit)
    throw ConfigError("key '" + prefix + "rate_limit' acts on the thruster lag, which " + prefix +
                      "time_constant = 0 turns off; allowed: " + prefix + "time_constant > 0 with it, or no rate limit");
}

ScenarioSettings read_scenario_settings(const ParameterValues& values) {
  ScenarioSettings s;
  s.simulation = read_parameters<SimulationSettings>(values, scenario_section::simulation);
  s.solver = read_parameters<SolverOptions>(values, scenario_section::solver);
  s.initial = read_parameters<InitialState>(values, scenario_section::initial);
  s.saturation = read_parameters<SaturationSettings>(values, scenario_section::saturation);
  s.actuator = read_parameters<ActuatorSettings>(values, scenario_section::actuator);
  s.output = read_parameters<OutputSettings>(values, scenario_section::output);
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
      .set(scenario_section::current, s.current)
      .set(scenario_section::wind, s.wind);
}

std::unique_ptr<Actuator> make_actuator(const SaturationSettings& saturation, const ActuatorSettings& actuator) {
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
