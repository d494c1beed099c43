#include "usvtrack/models/thruster_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace usv {

ThrusterDynamics::ThrusterDynamics(const ThrusterDynamicsParameters& p) : p_(p) {
  if (!(p_.time_constant > 0.0) || !std::isfinite(p_.time_constant))
    throw std::invalid_argument("the thruster time constant must be positive and finite");
  for (int i = 0; i < 3; ++i) {
    if (!(p_.rate_limit[i] > 0.0)) throw std::invalid_argument("thruster rate limits must be positive");
    if (p_.saturation && !(p_.limits[i] > 0.0)) throw std::invalid_argument("saturation limits must be positive");
  }
  if (!p_.saturation) p_.limits = Vec3::Constant(std::numeric_limits<double>::infinity());
}

void ThrusterDynamics::initial_state(double* state) const {
  for (int i = 0; i < 3; ++i) state[i] = 0.0;
}

Vec3 ThrusterDynamics::apply(const Vec3& tau_commanded, const double* state, double* state_derivative) const {
  const Vec3 tau_a(state[0], state[1], state[2]);
  if (state_derivative) {
    for (int i = 0; i < 3; ++i) {
      const double target = p_.saturation ? saturate(*p_.saturation, tau_commanded[i], p_.limits[i]) : tau_commanded[i];
      const double rate = (target - tau_a[i]) / p_.time_constant;  // first-order lag
      state_derivative[i] = std::clamp(rate, -p_.rate_limit[i], p_.rate_limit[i]);
    }
  }
  return tau_a;
}

ParameterReport ThrusterDynamics::report() const {
  ParameterReport r{{"model", {}, "thruster_dynamics",
                     "d tau_a/dt = clip((sat(tau_cmd) - tau_a) / T_a, -r, r), tau_applied = tau_a, tau_a(0) = 0"},
                    {"saturation", {}, p_.saturation ? saturation_shape_name(*p_.saturation) : "none", ""}};
  if (p_.saturation) r.push_back({"limits", {p_.limits[0], p_.limits[1], p_.limits[2]}, "", "tau_lim (N, N, N m)"});
  r.push_back({"time_constant", {p_.time_constant}, "", "T_a (s)"});
  if (std::isfinite(p_.rate_limit[0]) || std::isfinite(p_.rate_limit[1]) || std::isfinite(p_.rate_limit[2]))
    r.push_back({"rate_limit", {p_.rate_limit[0], p_.rate_limit[1], p_.rate_limit[2]}, "", "r (N/s, N/s, N m/s)"});
  return r;
}

}  // namespace usv
