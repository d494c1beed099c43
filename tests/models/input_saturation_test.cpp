#include <catch2/catch.hpp>

#include <cmath>

#include "models/input_saturation.hpp"

using namespace usv;

TEST_CASE("the smooth saturation of eq. (60) stays within the limits, is odd and has unit slope at zero") {
  const SmoothSaturation sat(Vec3(50, 50, 30));
  for (double tau : {-1e6, -200.0, -50.0, -1.0, 0.0, 1e-3, 49.0, 1e9}) {
    const Vec3 out = sat.apply(Vec3(tau, -tau, tau));
    CHECK(std::abs(out[0]) <= 50.0);
    CHECK(std::abs(out[2]) <= 30.0);
    CHECK(out[1] == -out[0]);
  }
  const double eps = 1e-6;
  CHECK(sat.apply(Vec3(eps, eps, eps))[2] / eps == Approx(1.0));
  CHECK(sat.apply(Vec3(50, 0, 0))[0] == Approx(50.0 * std::tanh(1.0)));
  CHECK_THROWS_AS(SmoothSaturation(Vec3(50, 0, 30)), std::invalid_argument);
}
