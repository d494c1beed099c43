#include "usvtrack/models/passive_observer.hpp"

#include <cmath>

#include "usvtrack/core/notation.hpp"

namespace usv {

namespace {
double wrapped(double angle) { return std::remainder(angle, 2.0 * pi); }  // in [-pi, pi]
}  // namespace

std::vector<std::string> PassiveObserver::state_names() const {
  return {"x_hat", "y_hat", "psi_hat", "u_hat", "v_hat", "r_hat", "b_hat_x", "b_hat_y", "b_hat_psi"};
}

void PassiveObserver::initial_state(const Vec3& eta_measured, const Vec3& /*nu_measured*/, double* x) const {
  for (int i = 0; i < 3; ++i) {
    x[i] = eta_measured[i];
    x[3 + i] = p_.nu_hat0[i];
    x[6 + i] = 0.0;
  }
}

void PassiveObserver::derivative(double t, const Vec3& eta_measured, const Vec3& /*nu_measured*/,
                                 const Vec3& tau_applied, const double* x, double* x_dot) const {
  const Vec3 eta_hat(x[0], x[1], x[2]), nu_hat(x[3], x[4], x[5]), b_hat(x[6], x[7], x[8]);
  Vec3 y_tilde = eta_measured - eta_hat;
  y_tilde[2] = wrapped(y_tilde[2]);
  const Mat3 rot = rotation(eta_measured[2]);
  RigidBodyTerms m;
  nominal_.evaluate(t, nu_hat, m);
  const Vec3 force = tau_applied - m.coriolis * nu_hat - m.damping * nu_hat;
  const Vec3 eta_hat_dot = rot * nu_hat + p_.K2.cwiseProduct(y_tilde);
  const Vec3 b_hat_dot = -b_hat / p_.bias_time_constant + p_.K3.cwiseProduct(y_tilde);
  const Vec3 nu_hat_dot = m.inertia.partialPivLu().solve(force) + rot.transpose() * (b_hat + p_.K4.cwiseProduct(y_tilde));
  for (int i = 0; i < 3; ++i) {
    x_dot[i] = eta_hat_dot[i];
    x_dot[3 + i] = nu_hat_dot[i];
    x_dot[6 + i] = b_hat_dot[i];
  }
}

void PassiveObserver::estimate(const double* x, Vec3& eta, Vec3& nu) const {
  eta = Vec3(x[0], x[1], x[2]);
  nu = Vec3(x[3], x[4], x[5]);
}

}  // namespace usv
