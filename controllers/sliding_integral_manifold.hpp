#pragma once
// The integral sliding manifold of the section 5.1 baselines (FTSMC and AI-FTSMC, the
// paper's ref. [57]):
//   s = omega_e + int_0^t ( xi1 sig^alpha1(eta_e) + xi2 sig^alpha2(omega_e) ) dt      (57)
// with alpha2 = 2 alpha1 / (alpha1 + 1). The integral is a controller state (zero at t = 0),
// so s(0) = omega_e(0).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct IntegralManifoldParameters {
  double xi1 = 20.8;
  double xi2 = 12.0;
  double alpha1 = 0.9;  // 0 < alpha1 < 1
  double alpha2() const { return 2.0 * alpha1 / (alpha1 + 1.0); }  // eq. (57)

  template <class Archive>
  void serialize(Archive& a) {
    a.real("xi1", xi1, "20.8", "xi_1 of eq. (57), section 5.1").above(0.0);
    a.real("xi2", xi2, "12", "xi_2 of eq. (57), section 5.1").above(0.0);
    a.real("alpha1", alpha1, "0.9", "alpha_1 of eq. (57), section 5.1; alpha_2 = 2 alpha_1 / (alpha_1 + 1)")
        .above(0.0)
        .below(1.0);
  }
};

class SlidingIntegralManifold {
 public:
  explicit SlidingIntegralManifold(const IntegralManifoldParameters& params) : p_(params) {}

  const IntegralManifoldParameters& parameters() const { return p_; }
  // The integrand of eq. (57): the derivative of the integral state.
  Vec3 integrand(const Vec3& eta_e, const Vec3& omega_e) const;
  // s of eq. (57) from omega_e and the integral state.
  Vec3 s(const Vec3& omega_e, const Vec3& integral) const { return omega_e + integral; }

 private:
  IntegralManifoldParameters p_;
};

}  // namespace usv
USVTRACK_API_END
