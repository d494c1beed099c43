#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/models/input_saturation.hpp"

using namespace usv;

namespace {
Vec3 apply(const InputSaturation& sat, const Vec3& tau) { return sat.apply(tau, nullptr, nullptr); }
}  // namespace

TEST_CASE("the smooth saturation of eq. (60) stays within the limits, is odd and has unit slope at zero") {
  const InputSaturation sat(SaturationShape::smooth, Vec3(50, 50, 30));
  for (double tau : {-1e6, -200.0, -50.0, -1.0, 0.0, 1e-3, 49.0, 1e9}) {
    const Vec3 out = apply(sat, Vec3(tau, -tau, tau));
    CHECK(std::abs(out[0]) <= 50.0);
    CHECK(std::abs(out[2]) <= 30.0);
    CHECK(out[1] == -out[0]);
  }
  const double eps = 1e-6;
  CHECK(apply(sat, Vec3(eps, eps, eps))[2] / eps == Approx(1.0));
  CHECK(apply(sat, Vec3(50, 0, 0))[0] == Approx(50.0 * std::tanh(1.0)));
  CHECK(sat.limits() == Vec3(50, 50, 30));
  CHECK_THROWS_AS(InputSaturation(SaturationShape::smooth, Vec3(50, 0, 30)), std::invalid_argument);
}

TEST_CASE("the hard clip passes commands inside the limits unchanged and cuts the others at the limit") {
  const InputSaturation clip(SaturationShape::clip, Vec3(50, 40, 30));
  CHECK(apply(clip, Vec3(49.5, -39.0, 0.25)) == Vec3(49.5, -39.0, 0.25));
  CHECK(apply(clip, Vec3(1e4, -1e4, 30.0001)) == Vec3(50, -40, 30));
  CHECK(saturate(SaturationShape::clip, -75.0, 50.0) == -50.0);
  CHECK(saturate(SaturationShape::smooth, -75.0, 50.0) == Approx(-50.0 * std::tanh(1.5)));
}
