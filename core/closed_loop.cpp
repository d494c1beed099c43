#include "usvtrack/core/closed_loop.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "usvtrack/core/notation.hpp"
#include "usvtrack/core/relative_velocity.hpp"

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
      .add(loop_state::actuator_state, actuator_states_)
      .add(loop_state::iae, 3)
      .add(loop_state::itae, 3)
      .add(loop_state::control_energy, 3);
  witnesses_ = {{"converged.x", Crossing::either}, {"converged.y", Crossing::either},
                {"converged.psi", Crossing::either}};
}

std::vector<double> ClosedLoop::initial_state(double /*t0*/, const Vec3& eta0, const Vec3& nu0) const {
  std::vector<double> y(size(), 0.0);
  for (int i = 0; i < 3; ++i) {
    y[eta_offset + i] = eta0[i];
    y[nu_offset + i] = nu0[i];
  }
  parts_.controller.initial_state(y.data() + controller_offset);
  parts_.actuator.initial_state(y.data() + actuator_offset());
  return y;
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
  const ActuatorView actuator(parts_.actuator, actuator_state);
  ControlInput in{t, s.eta, s.nu, s.eta_dot, ref, y + controller_offset, &actuator};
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
