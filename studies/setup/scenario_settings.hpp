#pragma once
// The scenario's own sections, one struct each: [simulation], [initial], [saturation], [actuator],
// [output], the environment's [ocean_current] and [wind] (models/environment/), and [solver]
// (SolverOptions, integrators/solver_options.hpp). Each declares its keys
// once (core/parameter_struct.hpp): scenario_schema() takes its specs from them and a Scenario
// reads them once, when it is built.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/scenario_values.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/integrators/solver_options.hpp"
#include "usvtrack/models/environment/ocean_current.hpp"
#include "usvtrack/models/environment/wind.hpp"
#include "usvtrack/models/input_saturation.hpp"
#include "usvtrack/models/passive_observer.hpp"

namespace usv {

// The section of each struct's keys, as scenario_schema() declares them.
namespace scenario_section {
inline constexpr const char* simulation = "simulation.";
inline constexpr const char* solver = "solver.";
inline constexpr const char* initial = "initial.";
inline constexpr const char* saturation = "saturation.";
inline constexpr const char* actuator = "actuator.";
inline constexpr const char* output = "output.";
inline constexpr const char* controller = "controller.";
inline constexpr const char* sensor = "sensor.";
inline constexpr const char* estimator = "estimator.";
inline constexpr const char* current = "ocean_current.";
inline constexpr const char* wind = "wind.";
}  // namespace scenario_section

// The most output samples of a run: at about 1 us a sample, 1e12 is days of sampling alone.
inline constexpr double max_output_intervals = 1e12;

// [simulation]: how long a run is, its output grid, when it has converged and settled.
struct SimulationSettings {
  double duration = 50.0;
  double output_interval = 0.01;
  Vec3 convergence_tolerance = Vec3::Constant(1e-3);  // per DOF: m, m, rad
  std::optional<double> convergence_relative;         // empty: the absolute band alone
  std::optional<double> settling_hold;       // empty: 5 s, or a fifth of the run when that is shorter
  std::optional<double> steady_state_start;  // empty: the controller's predefined time T
  double chattering_cutoff = 2.0;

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
    a.vec3_or_one("convergence_tolerance", convergence_tolerance, "1e-3",
                  "|eta_e,i| below this counts as converged; one value per DOF (x, y, psi), or one for all three",
                  "m, m, rad")
        .above(0);
    // Below 1: a band of |e_i(0)| or more holds the initial error itself, and the DOF settles at t0.
    a.optional_real("convergence_relative", convergence_relative,
                    "a band relative to the initial error: DOF i's band is the larger of convergence_tolerance_i and "
                    "this fraction of |eta_e,i(t0)| (0.02: 2%); empty: convergence_tolerance alone")
        .above(0)
        .below(1);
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
    // Above the closed loop's own frequencies (the references' are below 0.1 Hz, a predefined-time
    // transient of T = 1 s about 1 Hz): what is left is chattering or the hold's staircase.
    a.real("chattering_cutoff", chattering_cutoff, "2",
           "the frequency above which tau's power counts as chattering (the metric tau_high_frequency_fraction)", "Hz")
        .above(0);
  }
  // Even without a time series every sample is evaluated (the peak and variation of tau): a grid
  // of more than max_output_intervals samples would run for ever, and is refused (ConfigError).
  void check(const std::string& prefix) const;

  SimulationSpan span() const { return {0.0, duration, output_interval}; }
  double hold() const;  // settling_hold, or its default
  // The band of each DOF for a run that starts with the tracking error e0 = eta(t0) - eta_d(t0):
  // convergence_tolerance, or the relative band where it is wider (the absolute band is its floor,
  // so a DOF that starts on its reference still has one).
  Vec3 band(const Vec3& e0) const;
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

// [actuator]: per axis, thrusters that deliver the (saturated) command through a lag, at a limited
// rate; or a layout of thrusters (models/thruster_layout.hpp) that the command is allocated to.
enum class ActuatorModel { axes, thrusters };
struct ActuatorSettings {
  ActuatorModel model = ActuatorModel::axes;
  std::optional<std::string> thrusters;  // the layout file, with model = thrusters
  Vec3 axis_weights{1.0, 1.0, 1.0};
  double time_constant = 0.0;       // 0: no lag
  std::optional<Vec3> rate_limit;   // empty: none

  template <class Archive>
  void serialize(Archive& a) {
    a.choice("model", model, "axes", {{"axes", ActuatorModel::axes}, {"thrusters", ActuatorModel::thrusters}},
             "axes: tau per axis, through [saturation] and the lag below; thrusters: tau allocated to the thrusters of "
             "actuator.thrusters by weighted least squares within their limits, the vessel feeling B(alpha) f");
    a.optional_text("thrusters", thrusters,
                    "thruster layout file (CSV: name,type,x,y,angle,force_min,force_max,force_rate,angle_rate,weight; "
                    "docs/THRUSTERS.md), read relative to the working folder")
        .used_when("model", {"thrusters"});
    a.vec3("axis_weights", axis_weights, "1,1,1",
           "Q of the shortfall r' Q r, r = tau - B f, that the allocation minimises when the thrusters cannot give tau",
           "1/N^2, 1/N^2, 1/(N m)^2")
        .above(0)
        .components({"X", "Y", "N"})
        .used_when("model", {"thrusters"});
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
        .used_when({{unless("time_constant", {"0"}), when("model", {"axes"})}});
  }
  // A rate limit without a lag acts on nothing, and thrusters need their layout: refused (ConfigError).
  void check(const std::string& prefix) const;
};

// [controller], besides its name: sampled-data control with a zero-order hold (core/closed_loop.hpp,
// SampledControl).
struct SampledControlSettings {
  double sample_period = 0.0;
  double delay = 0.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("sample_period", sample_period, "0",
           "h_s: the law is evaluated at t0 + k h_s on what it measures and its tau held (zero-order hold) until the "
           "next sample, its state rates too; 0: the law acts continuously",
           "s")
        .at_least(0);
    a.real("delay", delay, "0",
           "the tau computed at a sample is applied from the sample + delay (0 <= delay <= controller.sample_period; "
           "0 for a continuous law); before t0 + delay tau is 0",
           "s")
        .at_least(0);
  }
  // A delay longer than a period, or with a continuous law: refused (ConfigError naming the keys).
  void check(const std::string& prefix) const;
  SampledControl loop_options() const { return {sample_period, delay}; }
};

// [sensor]: white Gaussian noise on what the law measures (core/closed_loop.hpp, MeasurementNoise).
struct SensorSettings {
  Vec3 eta_noise = Vec3::Zero();
  Vec3 nu_noise = Vec3::Zero();
  std::uint64_t seed = 1;
  double noise_period = 0.01;

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("eta_noise", eta_noise, "0,0,0", "standard deviation of the noise on the measured eta (0: exact)",
           "m, m, rad")
        .at_least(0);
    a.vec3("nu_noise", nu_noise, "0,0,0", "standard deviation of the noise on the measured nu (0: exact)",
           "m/s, m/s, rad/s")
        .at_least(0)
        .components({"u", "v", "r"});
    a.integer("seed", seed, "1", "seed of the noise (a draw per sample from (seed, sample index))")
        .at_least(0)
        .at_most(9007199254740992.0);
    a.real("noise_period", noise_period, "0.01",
           "for a continuous law (controller.sample_period = 0): a new noise draw every noise_period, held in between "
           "(white noise in an ODE is defined only so); a sampled law draws at its samples",
           "s")
        .above(0);
  }
  MeasurementNoise loop_options() const { return {eta_noise, nu_noise, seed, noise_period}; }
};

// [estimator]: what the law reads instead of the measurement (none: the measurement itself).
enum class EstimatorType { none, passive };
struct EstimatorSettings {
  EstimatorType type = EstimatorType::none;
  PassiveObserverParameters passive;

  template <class Archive>
  void serialize(Archive& a) {
    a.choice("type", type, "none", {{"none", EstimatorType::none}, {"passive", EstimatorType::passive}},
             "none: the law reads the measured eta and nu; passive: the nonlinear passive observer of Fossen and "
             "Strand (1999) on the nominal model, from the measured eta alone (models/passive_observer.hpp)");
    passive.serialize(a);
  }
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
  SampledControlSettings control;
  SensorSettings sensor;
  EstimatorSettings estimator;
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
// with a lag (and the saturation ahead of them), per axis; or the allocation to a layout of
// thrusters (actuator.model = thrusters, which takes no [saturation]: each thruster has its limits).
// Throws ConfigError for a layout file that does not read or holds a rate limit without a lag.
std::unique_ptr<Actuator> make_actuator(const SaturationSettings& saturation, const ActuatorSettings& actuator);

}  // namespace usv
