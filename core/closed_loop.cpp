#include "usvtrack/core/closed_loop.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "usvtrack/core/notation.hpp"
#include "usvtrack/core/relative_velocity.hpp"
#include "usvtrack/core/sensor_noise.hpp"

namespace usv {

namespace {
bool all_finite(const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// The integrands of the metrics: IAE = int |eta_e| dt (under Table 3), ITAE = int t |eta_e| dt,
// control energy = int tau_i^2 dt.
void write_quadrature_rates(double t, const LoopSample& s, double* q) {
  for (int i = 0; i < 3; ++i) {
    const double abs_error = std::abs(s.eta_e[i]);
    q[i] = abs_error;
    q[3 + i] = t * abs_error;
    q[6 + i] = s.tau_applied[i] * s.tau_applied[i];
  }
}
}  // namespace

ClosedLoop::ClosedLoop(ClosedLoopParts parts, ClosedLoopOptions options)
    : parts_(parts), options_(options), controller_states_(parts.controller.state_size()),
      actuator_states_(parts.actuator.state_size()) {
  layout_.add(loop_state::eta, 3)
      .add(loop_state::nu, 3)
      .add(loop_state::controller_state, controller_states_)
      .add(loop_state::actuator_state, actuator_states_);
  if (options_.estimator) {
    estimator_states_ = options_.estimator->state_size();
    layout_.add(loop_state::estimator_state, estimator_states_);
  }
  // The held entries exist only for the features that need them, so that a continuous noiseless
  // loop has the layout (and the numbers) it always had.
  const std::size_t first_held = layout_.size();
  const auto held = [this](const char* name, std::size_t n) {
    layout_.add(name, n);
    return layout_.block(name).offset;
  };
  if (sampled()) {
    signal_count_ = parts.controller.signal_names().size();
    held_.tau = held(loop_state::held_tau, 3);
    if (options_.sampling.delay > 0.0) held_.pending = held(loop_state::pending_tau, 3);
    held_.sliding = held(loop_state::held_sliding, 3);
    held_.rates = held(loop_state::held_rates, controller_states_);
    held_.signals = held(loop_state::held_signals, signal_count_);
  }
  if (sampled() || options_.noise.active()) held_.count = held(loop_state::sample_count, 1);
  if (options_.noise.active()) held_.noise = held(loop_state::measurement_noise, 6);
  discrete_size_ = layout_.size() - first_held;
  layout_.add(loop_state::iae, 3)
      .add(loop_state::itae, 3)
      .add(loop_state::control_energy, 3);
  witnesses_ = {{"converged.x", Crossing::either}, {"converged.y", Crossing::either},
                {"converged.psi", Crossing::either}};
}

std::vector<double> ClosedLoop::initial_state(double t0, const Vec3& eta0, const Vec3& nu0) const {
  std::vector<double> y(size(), 0.0);
  for (int i = 0; i < 3; ++i) {
    y[eta_offset + i] = eta0[i];
    y[nu_offset + i] = nu0[i];
  }
  parts_.controller.initial_state(y.data() + controller_offset);
  parts_.actuator.initial_state(y.data() + actuator_offset());
  // The first sample (and noise draw) is at t0; with a delay nothing is applied before t0 + delay.
  if (held_.noise != npos) draw_noise(y.data());
  else if (held_.count != npos) y[held_.count] += 1.0;
  if (options_.estimator) {
    Vec3 eta, nu;
    measure(y.data(), eta, nu);
    options_.estimator->initial_state(eta, nu, y.data() + estimator_offset());
  }
  if (sampled()) sample_law(t0, y.data());
  return y;
}

std::vector<PeriodicTimeEvent> ClosedLoop::periodic_events() const {
  const SampledControl& c = options_.sampling;
  if (c.period > 0.0) {
    std::vector<PeriodicTimeEvent> events{{loop_event::control_sample, 0.0, c.period}};
    // A delay of a whole period hands the command over at the next sample (take_sample does).
    if (c.delay > 0.0 && c.delay < c.period) events.push_back({loop_event::control_actuate, c.delay, c.period});
    return events;
  }
  if (options_.noise.active()) return {{loop_event::sensor_sample, 0.0, options_.noise.period}};
  return {};
}

bool ClosedLoop::apply_event(const EventRecord& event, double* y) const {
  if (sampled() && event.name == loop_event::control_sample) {
    take_sample(event.time, y);
    return true;
  }
  if (held_.pending != npos && event.name == loop_event::control_actuate) {
    std::copy(y + held_.pending, y + held_.pending + 3, y + held_.tau);
    return true;
  }
  if (!sampled() && held_.noise != npos && event.name == loop_event::sensor_sample) {
    draw_noise(y);
    return true;
  }
  return false;
}

void ClosedLoop::draw_noise(double* y) const {
  if (held_.noise == npos) return;
  const double k = y[held_.count];
  const MeasurementNoise& n = options_.noise;
  for (unsigned c = 0; c < 6; ++c) {
    const double sd = c < 3 ? n.eta_sd[c] : n.nu_sd[c - 3];
    y[held_.noise + c] = sd * standard_normal_sample(n.seed, static_cast<std::uint64_t>(k), c);
  }
  y[held_.count] = k + 1.0;
}

void ClosedLoop::measure(const double* y, Vec3& eta, Vec3& nu) const {
  eta = Vec3(y[0], y[1], y[2]);
  nu = Vec3(y[3], y[4], y[5]);
  if (held_.noise == npos) return;
  eta += Vec3(y[held_.noise], y[held_.noise + 1], y[held_.noise + 2]);
  nu += Vec3(y[held_.noise + 3], y[held_.noise + 4], y[held_.noise + 5]);
}

void ClosedLoop::sense(const double* y, Vec3& eta, Vec3& nu) const {
  if (options_.estimator) options_.estimator->estimate(y + estimator_offset(), eta, nu);
  else measure(y, eta, nu);
}

void ClosedLoop::take_sample(double t, double* y) const {
  if (held_.noise != npos) draw_noise(y);
  else y[held_.count] += 1.0;
  sample_law(t, y);
}

void ClosedLoop::sample_law(double t, double* y) const {
  Vec3 eta, nu;
  sense(y, eta, nu);
  const ActuatorView actuator(parts_.actuator, y + actuator_offset());
  ControlInput in{t, eta, nu, rotation(eta[2]) * nu, reference_at(t), y + controller_offset, &actuator};
  ControlOutput out;
  out.state_derivative = y + held_.rates;  // the rates held until the next sample
  out.signals = signal_count_ > 0 ? y + held_.signals : nullptr;
  parts_.controller.compute(in, out);
  for (int i = 0; i < 3; ++i) y[held_.sliding + i] = out.sliding[i];
  double* computed = held_.pending != npos ? y + held_.pending : y + held_.tau;
  // A delay of a whole period: the previous sample's command takes effect now, this one's at the next.
  if (held_.pending != npos && options_.sampling.delay >= options_.sampling.period)
    std::copy(y + held_.pending, y + held_.pending + 3, y + held_.tau);
  for (int i = 0; i < 3; ++i) computed[i] = out.tau[i];
}

void ClosedLoop::control_part(double t, const double* y, LoopSample& s, double* state_derivative,
                              double* actuator_derivative, double* controller_signals) const {
  s.t = t;
  s.eta = Vec3(y[0], y[1], y[2]);
  s.nu = Vec3(y[3], y[4], y[5]);
  const Mat3 rot = rotation(s.eta[2]);
  s.eta_dot = rot * s.nu;  // eq. (1), kinematics

  const ReferenceSample& ref = reference_at(t);
  s.eta_d = ref.position;
  s.eta_d_dot = ref.velocity;
  s.eta_d_ddot = ref.acceleration;
  s.eta_e = s.eta - s.eta_d;
  s.omega_e = s.eta_dot - s.eta_d_dot;

  const double* actuator_state = y + actuator_offset();
  if (senses()) sense(y, s.eta_sensed, s.nu_sensed);
  else {
    s.eta_sensed = s.eta;
    s.nu_sensed = s.nu;
  }
  if (sampled()) {
    // Between samples the law is not evaluated: what it gave at the last one is held.
    s.tau_commanded = Vec3(y[held_.tau], y[held_.tau + 1], y[held_.tau + 2]);
    s.sliding = Vec3(y[held_.sliding], y[held_.sliding + 1], y[held_.sliding + 2]);
    std::copy(y + held_.rates, y + held_.rates + controller_states_, state_derivative);
    if (controller_signals) std::copy(y + held_.signals, y + held_.signals + signal_count_, controller_signals);
    s.tau_applied = parts_.actuator.apply(s.tau_commanded, actuator_state, actuator_derivative);
    return;
  }
  const ActuatorView actuator(parts_.actuator, actuator_state);
  ControlInput in{t, s.eta, s.nu, s.eta_dot, ref, y + controller_offset, &actuator};
  if (senses()) {  // a continuous law reads through the held noise, or the estimate
    in.eta = s.eta_sensed;
    in.nu = s.nu_sensed;
    in.eta_dot = rotation(in.eta[2]) * in.nu;
  }
  ControlOutput out;
  out.state_derivative = state_derivative;
  out.signals = controller_signals;
  parts_.controller.compute(in, out);
  s.tau_commanded = out.tau;
  s.sliding = out.sliding;
  s.tau_applied = parts_.actuator.apply(out.tau, actuator_state, actuator_derivative);
}

int ClosedLoop::evaluate(double t, const double* y, double* ydot, LoopSample& s, double* controller_signals,
                         double* disturbance_signals) const {
  if (!all_finite(y, size() - quadrature_size())) return rhs_unrecoverable;
  control_part(t, y, s, ydot + controller_offset, ydot + actuator_offset(), controller_signals);
  if (options_.estimator) {  // it runs continuously on the measurement held since the last draw
    Vec3 eta_m, nu_m;
    measure(y, eta_m, nu_m);
    options_.estimator->derivative(t, eta_m, nu_m, s.tau_applied, y + estimator_offset(), ydot + estimator_offset());
  }
  s.disturbance = parts_.disturbance.force(t, s.eta, s.nu);
  if (disturbance_signals) parts_.disturbance.signals(t, s.eta, s.nu, disturbance_signals);

  if (parts_.current) {
    s.nu_dot = kinetics_in_current(parts_.plant, t, s.eta, s.nu, s.tau_applied + s.disturbance,
                                   parts_.current->at(t));
  } else {
    RigidBodyTerms plant;
    parts_.plant.evaluate(t, s.nu, plant);
    // eq. (1), kinetics: M nu_dot = tau + d - C(nu) nu - D(nu) nu
    const Vec3 rhs_force = s.tau_applied + s.disturbance - plant.coriolis * s.nu - plant.damping * s.nu;
    s.nu_dot = plant.inertia.partialPivLu().solve(rhs_force);
  }

  for (int i = 0; i < 3; ++i) {
    ydot[eta_offset + i] = s.eta_dot[i];
    ydot[nu_offset + i] = s.nu_dot[i];
  }
  std::fill(ydot + discrete_offset(), ydot + discrete_offset() + discrete_size_, 0.0);  // held, not integrated
  write_quadrature_rates(t, s, ydot + iae_offset());
  return all_finite(ydot, size()) ? rhs_ok : rhs_recoverable;
}

int ClosedLoop::quadrature_rhs(double t, const double* y, double* qdot) const {
  LoopSample s;
  const int flag = control(t, y, s);
  if (flag != rhs_ok) return flag;
  write_quadrature_rates(t, s, qdot);
  return all_finite(qdot, quadrature_size()) ? rhs_ok : rhs_recoverable;
}

int ClosedLoop::control(double t, const double* y, LoopSample& sample) const { return control(t, y, sample, nullptr); }

int ClosedLoop::control(double t, const double* y, LoopSample& sample, double* controller_signals) const {
  if (!all_finite(y, size() - quadrature_size())) return rhs_unrecoverable;
  // The controller states' derivatives are not wanted here; a controller has few states.
  std::array<double, 16> small{};
  std::vector<double> large;
  double* state_derivative = small.data();
  if (controller_states_ > small.size()) {
    large.resize(controller_states_);
    state_derivative = large.data();
  }
  control_part(t, y, sample, state_derivative, nullptr, controller_signals);
  return rhs_ok;
}

const ReferenceSample& ClosedLoop::reference_at(double t) const {
  if (!(t == reference_time_)) {  // NaN at first: never equal
    reference_ = parts_.reference.at(t);
    reference_time_ = t;
  }
  return reference_;
}

int ClosedLoop::rhs(double t, const double* y, double* ydot) const {
  LoopSample sample;
  return evaluate(t, y, ydot, sample, nullptr, nullptr);
}

void ClosedLoop::witness_values(double t, const double* y, double* g) const {
  const ReferenceSample& ref = reference_at(t);
  for (int i = 0; i < 3; ++i) g[i] = std::abs(y[eta_offset + i] - ref.position[i]) - options_.convergence_tolerance[i];
}

}  // namespace usv
