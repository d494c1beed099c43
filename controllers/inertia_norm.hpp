#pragma once
// ||M^{-1}||_2, the factor of the switching gains D_1 of eq. (32) and D1_hat of eq. (42).
#include <limits>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

// ||M^{-1}||_2 = 1 / sigma_min(M) (rotation-invariant, so also the earth-frame norm of eq. 32).
double inverse_inertia_norm(const Mat3& inertia);

// inverse_inertia_norm, recomputed only when M changes: the built-in nominal model's M_n is
// constant, a plugin's may vary. It holds the last value, so one controller serves one run at a time
// (as every controller does: a study builds one per run).
class InverseInertiaNorm {
 public:
  double operator()(const Mat3& inertia) const;

 private:
  mutable Mat3 last_inertia_ = Mat3::Constant(std::numeric_limits<double>::quiet_NaN());
  mutable double last_value_ = 0.0;
};

}  // namespace usv
USVTRACK_API_END
