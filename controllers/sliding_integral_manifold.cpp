#include "usvtrack/controllers/sliding_integral_manifold.hpp"

#include "usvtrack/core/notation.hpp"

namespace usv {

Vec3 SlidingIntegralManifold::integrand(const Vec3& eta_e, const Vec3& omega_e) const {
  return p_.xi1 * sig(eta_e, p_.alpha1) + p_.xi2 * sig(omega_e, p_.alpha2());  // eq. (57)
}

std::vector<ParameterSpec> integral_manifold_parameter_specs() {
  auto xi1 = real_param("xi1", "20.8", "xi_1 of eq. (57), section 5.1");
  auto xi2 = real_param("xi2", "12", "xi_2 of eq. (57), section 5.1");
  auto alpha1 = real_param("alpha1", "0.9", "alpha_1 of eq. (57), section 5.1; alpha_2 = 2 alpha_1 / (alpha_1 + 1)");
  return {above(xi1, 0.0), above(xi2, 0.0), below(above(alpha1, 0.0), 1.0)};
}

IntegralManifoldParameters read_integral_manifold_parameters(const ParameterView& p) {
  IntegralManifoldParameters m;
  m.xi1 = p.real("xi1");
  m.xi2 = p.real("xi2");
  m.alpha1 = p.real("alpha1");
  return m;
}

}  // namespace usv
