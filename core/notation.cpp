#include "usvtrack/core/notation.hpp"

#include <cmath>

namespace usv {

double sign(double x) { return (x > 0.0) - (x < 0.0); }

double sig(double x, double beta) { return std::pow(std::abs(x), beta) * sign(x); }

Vec3 sig(const Vec3& x, double beta) { return {sig(x[0], beta), sig(x[1], beta), sig(x[2], beta)}; }

double sat(double x, double h) { return std::abs(x) <= h ? x / h : sign(x); }  // eq. (53)

Vec3 sat(const Vec3& x, double h) { return {sat(x[0], h), sat(x[1], h), sat(x[2], h)}; }

Vec3 sign(const Vec3& x) { return {sign(x[0]), sign(x[1]), sign(x[2])}; }

Vec3 abs_pow(const Vec3& x, double beta) {
  return {std::pow(std::abs(x[0]), beta), std::pow(std::abs(x[1]), beta), std::pow(std::abs(x[2]), beta)};
}

Mat3 rotation(double psi) {  // eq. (2)
  const double c = std::cos(psi), s = std::sin(psi);
  Mat3 r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Mat3 skew_yaw(double r) {
  Mat3 s;
  s << 0.0, -r, 0.0, r, 0.0, 0.0, 0.0, 0.0, 0.0;
  return s;
}

Vec3 switching(const Vec3& s, Switching kind, double boundary_layer_h) {
  return kind == Switching::sign ? sign(s) : sat(s, boundary_layer_h);
}

}  // namespace usv
