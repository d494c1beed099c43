#pragma once
// The paper's notation (section 1, "Notation"), element-wise on 3-vectors,
// and the kinematic rotation of eq. (2).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

// sign(x) with sign(0) = 0.
double sign(double x);
// sig^beta(x) = |x|^beta sign(x).
double sig(double x, double beta);
Vec3 sig(const Vec3& x, double beta);
// f_sat of eq. (53): x/h inside the boundary layer |x| <= h, sign(x) outside.
double sat(double x, double h);
Vec3 sat(const Vec3& x, double h);
Vec3 sign(const Vec3& x);
// |x|^beta element-wise.
Vec3 abs_pow(const Vec3& x, double beta);

// R(psi), eq. (2): body frame to earth frame.
Mat3 rotation(double psi);
// S(r) with dR/dt = R(psi) S(r).
Mat3 skew_yaw(double r);

// Which switching function a sliding-mode law uses in place of sign(s).
enum class Switching { sign, sat };
Vec3 switching(const Vec3& s, Switching kind, double boundary_layer_h);

}  // namespace usv
USVTRACK_API_END
