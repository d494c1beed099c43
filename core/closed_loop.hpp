#pragma once
// The closed loop as an ODE. Core assembles the state
//   y = [eta (3), nu (3), controller states (n_c), actuator states (n_a), estimator states (n_e), held (discrete) entries,
//        IAE (3), ITAE (3), control energy (3)]
// so that the metrics of Table 2-5 are integrated to the solver's accuracy, and evaluates
// plant, disturbance, actuator and controller in one place for both the right-hand side
// and the recorded outputs. The loop reports that arrangement as its layout (layout(): the
// blocks of loop_state below by name, with offset and size), so that code reading a state
// takes a block by name and only this class knows where each one starts.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/ocean_current.hpp"
#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/state_estimator.hpp"
#include "usvtrack/core/state_layout.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The blocks of the closed loop's state, in order (ClosedLoop::layout()); the last three are the
// integrals (OdeSystem::quadrature_size()).
namespace loop_state {
inline constexpr const char* eta = "eta";                            // 3: x, y, psi
inline constexpr const char* nu = "nu";                              // 3: u, v, r
inline constexpr const char* controller_state = "controller_state";  // the controller's (n_c, maybe 0)
inline constexpr const char* actuator_state = "actuator_state";      // the actuator's (n_a, maybe 0)
inline constexpr const char* estimator_state = "estimator_state";    // the estimator's (only with one)
// The discrete (held) entries, present only with sampled-data control or measurement noise
// (ClosedLoopOptions::sampling, ::noise): changed at the loop's events only, never integrated.
inline constexpr const char* held_tau = "held_tau";          // 3: the command in force (zero-order hold)
inline constexpr const char* pending_tau = "pending_tau";    // 3: computed, applied after the delay
inline constexpr const char* held_sliding = "held_sliding";  // 3: the law's s at the last sample
inline constexpr const char* held_rates = "held_rates";      // n_c: the law's state rates at the last sample
inline constexpr const char* held_signals = "held_signals";  // the law's signals at the last sample
inline constexpr const char* sample_count = "sample_count";  // 1: samples taken (the noise's index)
inline constexpr const char* measurement_noise = "measurement_noise";  // 6: on eta, then nu
inline constexpr const char* iae = "iae";                            // 3: int |eta_e| dt
inline constexpr const char* itae = "itae";                          // 3: int t |eta_e| dt
inline constexpr const char* control_energy = "control_energy";      // 3: int tau_applied,i^2 dt
}  // namespace loop_state

struct ClosedLoopParts {
  const VesselModel& plant;  // the actual vessel (with parameter variations, if any)
  const Disturbance& disturbance;
  const Reference& reference;
  const Actuator& actuator;
  const Controller& controller;
  // A current the vessel moves in (the kinetics then take the relative velocity,
  // core/relative_velocity.hpp); none: still water, eq. (1) as it stands.
  const OceanCurrent* current = nullptr;
};

// Sampled-data control: the law is evaluated only at t0 + k period, on what it measures there, and
// its tau held (zero-order hold) until the next sample, applied from the sample + delay. Its state
// rates are held from the sample as well: between samples the law's states move as the forward
// Euler step x_k+1 = x_k + period f(x_k, y_k) of a digital controller (and the law is never evaluated
// on the continuous state between samples). period 0: the law is continuous (no held entries).
struct SampledControl {
  double period = 0.0;
  double delay = 0.0;  // 0 <= delay <= period; 0 with a continuous law
};

// White Gaussian noise on the measured eta and nu, per component standard deviations, drawn at each
// sample of a sampled law, or, for a continuous law, every `period` and held in between (white noise
// in an ODE is defined only so). The k-th draw is core/sensor_noise.hpp's of (seed, k).
struct MeasurementNoise {
  Vec3 eta_sd = Vec3::Zero();  // m, m, rad
  Vec3 nu_sd = Vec3::Zero();   // m/s, m/s, rad/s
  std::uint64_t seed = 1;
  double period = 0.01;  // s, for a continuous law
  bool active() const { return (eta_sd.array() != 0.0).any() || (nu_sd.array() != 0.0).any(); }
};

struct ClosedLoopOptions {
  Vec3 convergence_tolerance = Vec3::Constant(1e-3);  // |eta_e,i| below this counts as converged
  SampledControl sampling;
  MeasurementNoise noise;
  // The state estimator the law reads instead of the measurement (null: the law reads the
  // measurement); it must outlive the loop, as the parts do.
  const StateEstimator* estimator = nullptr;
};

// The names of the loop's periodic events.
namespace loop_event {
inline constexpr const char* control_sample = "controller.sample";    // the law evaluated, its tau held
inline constexpr const char* control_actuate = "controller.actuate";  // the held tau replaced after the delay
inline constexpr const char* sensor_sample = "sensor.sample";         // a new noise draw (continuous law)
}  // namespace loop_event

// Everything known at one (t, y): what the time series records.
struct LoopSample {
  double t = 0.0;
  Vec3 eta, nu, eta_dot, nu_dot;
  Vec3 eta_d, eta_d_dot, eta_d_ddot;
  Vec3 eta_e, omega_e;  // eta - eta_d, eta_dot - eta_d_dot
  Vec3 tau_commanded, tau_applied, disturbance, sliding;
  // What the law reads: the measurement, or the estimator's estimate (zero until a sample sets them).
  Vec3 eta_sensed = Vec3::Zero(), nu_sensed = Vec3::Zero();
};

class ClosedLoop final : public OdeSystem {
 public:
  ClosedLoop(ClosedLoopParts parts, ClosedLoopOptions options = {});

  std::size_t size() const override { return layout_.size(); }
  // IAE, ITAE and control energy are integrals of the states: the integrator keeps them apart.
  std::size_t quadrature_size() const override { return 9; }
  // The blocks of the state by name (loop_state), with offset and size.
  const StateLayout& layout() const { return layout_; }
  std::size_t controller_state_count() const { return controller_states_; }
  std::size_t actuator_state_count() const { return actuator_states_; }

  std::vector<double> initial_state(double t0, const Vec3& eta0, const Vec3& nu0) const;

  int rhs(double t, const double* y, double* ydot) const override;
  // d/dt [IAE, ITAE, energy]: needs the controller and the actuator but neither the plant nor
  // the disturbance (the controller does not measure them), so it skips the wave loads.
  int quadrature_rhs(double t, const double* y, double* qdot) const override;
  // The control part alone at (t, y): eta_e, omega_e, reference, tau commanded and applied,
  // sliding variable (the fields of sample the plant and the disturbance do not set).
  int control(double t, const double* y, LoopSample& sample) const;
  // The same, and the controller's signals (signal_names().size() entries).
  int control(double t, const double* y, LoopSample& sample, double* controller_signals) const;
  // Fills sample (and controller/disturbance signals when non-null); same code path as rhs.
  int evaluate(double t, const double* y, double* ydot, LoopSample& sample, double* controller_signals,
               double* disturbance_signals) const;

  // Witness functions "converged.x|y|psi": |eta_e,i| - tolerance_i.
  const std::vector<WitnessSpec>& witnesses() const override { return witnesses_; }
  void witness_values(double t, const double* y, double* g) const override;
  std::vector<TimeEvent> time_events() const override { return parts_.controller.time_events(); }
  // The held entries (none for a continuous law without noise), the samples and the delayed
  // actuations that change them.
  std::size_t discrete_size() const override { return discrete_size_; }
  std::vector<PeriodicTimeEvent> periodic_events() const override;
  bool apply_event(const EventRecord& event, double* y) const override;
  bool sampled() const { return options_.sampling.period > 0.0; }
  // The law reads something other than the true state (noise or an estimator).
  bool senses() const { return options_.noise.active() || options_.estimator; }

  const ClosedLoopParts& parts() const { return parts_; }
  const ClosedLoopOptions& options() const { return options_; }

 private:
  // Kinematics, reference, controller and actuator at (t, y); writes the derivatives of the
  // controller's and the actuator's states (n_c + n_a entries from state_derivative, or the
  // controller's alone when actuator_derivative is null) and its signals (or none when null).
  void control_part(double t, const double* y, LoopSample& s, double* state_derivative,
                    double* actuator_derivative, double* controller_signals) const;

  // The reference at t, kept for the next call: the Newton iterations, the Jacobian's columns,
  // the integrals and the witness functions of one step all ask at the same t. The cache makes
  // a ClosedLoop serve one simulation at a time (each run builds its own).
  const ReferenceSample& reference_at(double t) const;
  // A sample of a sampled law at t: the measurement (with its noise), the law evaluated on it, its
  // outputs into the held entries of y.
  void take_sample(double t, double* y) const;
  // The law's evaluation at a sample t, on what it reads there (after the sample's noise draw).
  void sample_law(double t, double* y) const;
  // What the law reads at y: the measurement, or the estimate from it.
  void sense(const double* y, Vec3& eta, Vec3& nu) const;
  // The next noise draw into the measurement_noise entries of y (sample_count counts them).
  void draw_noise(double* y) const;
  // The measured eta, nu (the true ones plus the held noise, when there is noise).
  void measure(const double* y, Vec3& eta, Vec3& nu) const;

  // Where the blocks start, for the right-hand side; layout_ says the same by name.
  static constexpr std::size_t eta_offset = 0;
  static constexpr std::size_t nu_offset = 3;
  static constexpr std::size_t controller_offset = 6;
  std::size_t actuator_offset() const { return controller_offset + controller_states_; }
  std::size_t estimator_offset() const { return actuator_offset() + actuator_states_; }
  std::size_t discrete_offset() const { return estimator_offset() + estimator_states_; }
  std::size_t iae_offset() const { return discrete_offset() + discrete_size_; }
  // Where each held block starts (its layout_ block's offset); npos when it is absent.
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();
  struct HeldOffsets {
    std::size_t tau = npos, pending = npos, sliding = npos, rates = npos, signals = npos, count = npos, noise = npos;
  };

  ClosedLoopParts parts_;
  ClosedLoopOptions options_;
  mutable double reference_time_ = std::numeric_limits<double>::quiet_NaN();
  mutable ReferenceSample reference_;
  std::size_t controller_states_;
  std::size_t actuator_states_;
  std::size_t estimator_states_ = 0;
  std::size_t signal_count_ = 0;
  std::size_t discrete_size_ = 0;
  HeldOffsets held_;
  StateLayout layout_;
  std::vector<WitnessSpec> witnesses_;
};

}  // namespace usv
USVTRACK_API_END
