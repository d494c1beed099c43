#include "usvtrack/controllers/sliding_integral_manifold.hpp"

#include "usvtrack/core/notation.hpp"

namespace usv {

Vec3 SlidingIntegralManifold::integrand(const Vec3& eta_e, const Vec3& omega_e) const {
  return p_.xi1 * sig(eta_e, p_.alpha1) + p_.xi2 * sig(omega_e, p_.alpha2());  // eq. (57)
}

}  // namespace usv
