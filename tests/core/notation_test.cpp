#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/notation.hpp"

using namespace usv;

TEST_CASE("R(psi) is a rotation: orthogonal with determinant one") {
  for (double psi : {-7.0, -pi, -1.0, 0.0, 0.3, 2.0, 10.0}) {
    const Mat3 r = rotation(psi);
    CHECK((r.transpose() * r - Mat3::Identity()).norm() < 1e-15);
    CHECK(r.determinant() == Approx(1.0).margin(1e-15));
    CHECK(r.norm() == Approx(std::sqrt(3.0)));
  }
}

TEST_CASE("dR/dt equals R(psi) S(r), the property eq. (6) relies on") {
  const double psi = 0.7, r = -0.4, h = 1e-6;
  const Mat3 numeric = (rotation(psi + r * h) - rotation(psi - r * h)) / (2.0 * h);
  CHECK((numeric - rotation(psi) * skew_yaw(r)).norm() < 1e-9);
}

TEST_CASE("sig^beta keeps the sign and raises the magnitude") {
  CHECK(sig(-8.0, 1.0 / 3.0) == Approx(-2.0));
  CHECK(sig(4.0, 0.5) == Approx(2.0));
  CHECK(sig(0.0, 0.5) == 0.0);
  const Vec3 v = sig(Vec3(-1.0, 0.0, 9.0), 0.5);
  CHECK(v[0] == Approx(-1.0));
  CHECK(v[2] == Approx(3.0));
}

TEST_CASE("the sat function of eq. (53) is linear inside the layer and equals sign outside") {
  const double h = 0.05;
  CHECK(sat(0.01, h) == Approx(0.2));
  CHECK(sat(-0.05, h) == Approx(-1.0));
  CHECK(sat(0.2, h) == 1.0);
  CHECK(sat(-3.0, h) == -1.0);
  CHECK(sat(0.0, h) == 0.0);
  // continuous at the layer's edge
  CHECK(sat(h * (1 - 1e-12), h) == Approx(1.0));
  CHECK(switching(Vec3(0.01, -1, 2), Switching::sign, h) == Vec3(1, -1, 1));
}
