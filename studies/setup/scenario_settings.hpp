#pragma once
// The scenario's own sections, one struct each: [simulation], [initial], [saturation], [actuator],
// [output], the environment's [ocean_current] and [wind] (models/environment/), and [solver] (SolverOptions, integrators/solver_options.hpp). Each declares its keys
// once (core/parameter_struct.hpp): scenario_schema() takes its specs from them and a Scenario
// reads them once, when it is built.
#include <memory>
#include <optional>
#include <string>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/scenario_values.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/integrators/solver_options.hpp"
#include "usvtrack/models/environment/ocean_current.hpp"
#include "usvtrack/models/environment/wind.hpp"
#include "usvtrack/models/input_saturation.hpp"

namespace usv {

// The section of each struct's keys, as scenario_schema() declares them.
namespace scenario_section {
inline constexpr const char* simulation = "simulation.";
inline constexpr const char* solver = "solver.";
inline constexpr const char* initial = "initial.";
inline constexpr const char* saturation = "saturation.";
inline constexpr const char* actuator = "actuator.";
inline constexpr const char* output = "output.";
inline constexpr const char* current = "ocean_current.";
inline constexpr const char* wind = "wind.";
}  // namespace scenario_section

// The most output samples of a run: at about 1 us a sample, 1e12 is days of sampling alone.
inline constexpr double max_output_intervals = 1e12;

// [simulation]: how long a run is, its output grid, when it has converged and settled.
struct SimulationSettings {
  double duration = 50.0;
  double output_interval = 0.01;
  double convergence_tolerance = 1e-3;
  std::optional<double> settling_hold;       // empty: 5 s, or a fifth of the run when that is shorter
  std::optional<double> steady_state_start;  // empty: the controller's predefined time T

  template <class Archive>
  void serialize(Archive& a) {
    // A run shorter than 1e-12 s ends where it starts: the integrator takes a time within its rounding
    // of t0 for t0 itself (integrators/simulator.cpp), and the run reported 0 s as completed.
    a.real("duration", duration, "50", "simulated time; at least 1e-12 s, below which the run would end where it starts",
           "s")
        .at_least(1e-12);
    a.real("output_interval", output_interval, "0.01",
           "time-series sampling interval (0: ends only); at most 1e12 intervals per run, each sample costing a "
           "controller evaluation (1e-300 sampled for ever)",
           "s")
        .at_least(0);
    a.real("convergence_tolerance", convergence_tolerance, "1e-3", "|eta_e,i| below this counts as converged (m, m, rad)")
        .above(0);
    a.optional_real("settling_hold", settling_hold,
                    "a DOF has settled at t_s only if it stays in the band to the end and the run goes on for this long "
                    "after t_s; empty: 5 s, or a fifth of the run when that is shorter",
                    "s")
        .at_least(0);
    a.optional_real("steady_state_start", steady_state_start,
                    "start of the window of the after-T figures (time in band, sup |eta_e|); empty: the controller's "
                    "predefined time T (none for a controller without T)",
                    "s")
        .at_least(0);
  }
  // Even without a time series every sample is evaluated (the peak and variation of tau): a grid
  // of more than max_output_intervals samples would run for ever, and is refused (ConfigError).
  void check(const std::string& prefix) const;

  SimulationSpan span() const { return {0.0, duration, output_interval}; }
  double hold() const;  // settling_hold, or its default
};

// [initial]: the state the vessel starts from.
struct InitialState {
  Vec3 eta{-1.0, -2.0, -pi / 6.0};
  Vec3 nu = Vec3::Zero();

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("eta", eta, "-1,-2,-pi/6", "eta(0) = [x, y, psi]", "m, m, rad");
    a.vec3("nu", nu, "0,0,0", "nu(0) = [u, v, r]", "m/s, m/s, rad/s").components({"u", "v", "r"});
  }
};

// [saturation]: the limits of eq. (60) on the commanded force, or a hard clip to them.
struct SaturationSettings {
  bool enabled = false;
  SaturationShape model = SaturationShape::smooth;
  Vec3 limits{50.0, 50.0, 30.0};

  template <class Archive>
  void serialize(Archive& a) {
    a.boolean("enabled", enabled, "false", "limit the commanded tau to saturation.limits (eq. 60)");
    a.choice("model", model, "smooth", {{"smooth", SaturationShape::smooth}, {"clip", SaturationShape::clip}},
             "smooth: tau_lim tanh(tau / tau_lim), eq. (60); clip: a hard clip to [-tau_lim, tau_lim]")
        .used_when("enabled", {"true"});
    a.vec3("limits", limits, "50,50,30", "tau_lim of eq. (60), per axis", "N, N, N m")
        .above(0)
        .components({"X", "Y", "N"})
        .used_when("enabled", {"true"});
  }
};

// [actuator]: thrusters that deliver the (saturated) command through a lag, at a limited rate.
struct ActuatorSettings {
  double time_constant = 0.0;       // 0: no lag
  std::optional<Vec3> rate_limit;   // empty: none

  template <class Archive>
  void serialize(Archive& a) {
    // Below 1e-6 s a lag is no model of a thruster (the vessel's own time scales are above 0.1 s) and
    // more than the solver can resolve: with T_a = 1e-7 s CVODE failed its error test on section 5.1,
    // at 1e-300 its Jacobian; 1e-6 s took 1e6 steps for 5 s of it, 1e-4 s 12000.
    a.real("time_constant", time_constant, "0",
           "T_a of the thruster lag d tau_a/dt = (sat(tau_cmd) - tau_a) / T_a (0: no lag, tau_applied = sat(tau_cmd)); "
           "a lag is at least 1e-6 s, below which it is no thruster's and more than the solver can resolve (1e-7 s "
           "fails on section 5.1)",
           "s")
        .at_least(1e-6)
        .also_allowing(0.0);
    a.optional_vec3("rate_limit", rate_limit, "largest |d tau_a/dt| per axis, on the thruster lag (empty: none)",
                    "N/s, N/s, N m/s")
        .above(0)
        .components({"X", "Y", "N"})
        .used_when({{unless("time_constant", {"0"})}});
  }
  // A rate limit without a lag acts on nothing: refused (ConfigError).
  void check(const std::string& prefix) const;
};

// [output]: which files a run writes, and how much a run or a study may write.
struct OutputSettings {
  bool timeseries = true;
  double max_bytes = 4e9;
  bool errors = false;
  double errors_interval = 0.1;

  template <class Archive>
  void serialize(Archive& a) {
    a.boolean("timeseries", timeseries, "true", "write timeseries.csv");
    a.real("max_bytes", max_bytes, "4e9",
           "the most a run or a study may write (estimated before anything runs): above it the command is refused, "
           "saying the size",
           "bytes")
        .above(0);
    a.boolean("errors", errors, "false",
              "write errors.csv (t and the tracking errors, every output.errors_interval): the error envelope of a "
              "Monte Carlo study is drawn from them (montecarlo turns it on)");
    a.real("errors_interval", errors_interval, "0.1",
           "spacing of the rows of errors.csv (a multiple of simulation.output_interval)", "s")
        .above(0)
        .used_when("errors", {"true"});
  }
};

// Every section the scenario itself declares, as one run reads them.
struct ScenarioSettings {
  SimulationSettings simulation;
  SolverOptions solver;
  InitialState initial;
  SaturationSettings saturation;
  ActuatorSettings actuator;
  OutputSettings output;
  CurrentParameters current;  // the water the vessel moves in (none: still water)
  WindParameters wind;        // loads added to the disturbance's (speed 0: none)
};

// Each struct read from checked values, under its section (scenario_section); throws ConfigError
// for what a struct's check() refuses.
ScenarioSettings read_scenario_settings(const ParameterValues& values);

// Each struct of s into values made from structs, under its section: a program that builds its
// scenario (ScenarioValues values(scenario_schema())) sets these, the selector keys and the parts'
// structs, and the rest take their defaults.
ScenarioValues& set_scenario_settings(ScenarioValues& values, const ScenarioSettings& s);

// The actuators of the saturation and actuator sections: none (ideal), a saturation, or thrusters
// with a lag (and the saturation ahead of them).
std::unique_ptr<Actuator> make_actuator(const SaturationSettings& saturation, const ActuatorSettings& actuator);

}  // namespace usv
