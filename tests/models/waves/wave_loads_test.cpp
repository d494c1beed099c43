#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/wave_loads.hpp"

using namespace usv::waves;
using usv::pi;
using usv::Vec3;

TEST_CASE("each first-order load is finite at head, beam and following seas and at omega = 0", "[waves]") {
  const VesselDimensions d;
  for (double chi : {0.0, 0.5 * pi, pi, -0.5 * pi, 1.5 * pi})
    for (double omega : {0.0, 1e-9, 3.0, 8.8, 14.0 * pi}) {
      const double k = omega * omega / d.gravity;
      const Vec3 f = first_order_component(k, 0.01, chi, 0.7, d);
      CHECK(f.allFinite());
      const Vec3 drift = drift_component(k, omega == 0.0 ? 0.0 : 0.01, chi, d);
      CHECK(drift.allFinite());
    }
  // At omega = 0 nothing is loaded: C_i = 0 and the amplitude is 0 there (S(0) = 0).
  CHECK(first_order_component(0.0, 0.0, 0.3, 0.2, d).isZero(0.0));
  CHECK(drift_component(0.0, 0.0, 0.3, d).isZero(0.0));
}

TEST_CASE("the sinc forms tend to the singular points' limits", "[waves]") {
  CHECK(sinc(0.0) == 1.0);
  CHECK(yaw_factor(0.0) == 0.0);
  CHECK(yaw_factor(1e-8) == Approx(1e-8 / 3.0).epsilon(1e-14));
  CHECK(depth_factor_over_k(0.0, 0.12) == 0.12);
  CHECK(depth_factor_over_k(1e-12, 0.12) == Approx(0.12).epsilon(1e-12));
  // Both sides of the series switch at |E| = 1/2 agree.
  const double below = yaw_factor(std::nextafter(0.5, 0.0));
  const double above = (std::sin(0.5) / 0.5 - std::cos(0.5)) / 0.5;
  CHECK(below == Approx(above).epsilon(1e-14));
}

TEST_CASE("the sinc forms agree with the raw formulas (15)-(17) away from the singular points to 1e-12 relative", "[waves]") {
  const VesselDimensions d;
  int compared = 0;
  for (double omega = 2.0; omega < 44.0; omega += 1.37)
    for (double chi = 0.05; chi < 2.0 * pi; chi += 0.29) {
      const double k = omega * omega / d.gravity;
      const double e = k * d.length * std::cos(chi) / 2.0, f = k * d.breadth * std::sin(chi) / 2.0;
      if (std::abs(e) < 0.5 || std::abs(f) < 1e-3) continue;  // near the singular points (raw form cancels)
      for (double arg : {0.3, 2.1, -4.0}) {
        const Vec3 a = first_order_component(k, 0.004, chi, arg, d);
        const Vec3 b = first_order_component_raw(k, 0.004, chi, arg, d);
        for (int i = 0; i < 3; ++i) CHECK(std::abs(a[i] - b[i]) <= 1e-12 * std::abs(b[i]) + 1e-300);
        ++compared;
      }
    }
  CHECK(compared > 1000);
}

TEST_CASE("the drift coefficients follow eqs. (21)-(23) and stay finite for very long waves", "[waves]") {
  const DriftCoefficients c = drift_coefficients(1.0);
  CHECK(c.x == Approx(0.05 - 0.2 + 0.75 - 0.51));
  CHECK(c.y == Approx(0.46 + 6.83 - 15.65 + 8.44));
  CHECK(c.n == Approx(-0.11 + 0.68 - 0.79 + 0.21));
  const VesselDimensions d;
  const double k = 1e-20;  // lambda / L about 5e20
  CHECK(drift_component(k, 1e-30, 0.4, d).allFinite());
}

TEST_CASE("the encounter phase uses omega_e = omega - omega^2 V cos(chi) / g and the spatial one k x", "[waves]") {
  const Vec3 eta{2.0, -1.0, 0.4}, nu{0.3, 0.4, 0.0};  // V = 0.5 m/s
  const double omega = 6.0, theta = 1.2, g = 9.8, t = 3.0, eps = 0.25;
  const double we = omega - omega * omega * 0.5 * std::cos(0.4 - theta) / g;
  CHECK(phase_argument(WavePhase::encounter, omega, theta, eps, t, eta, nu, g) == Approx(we * t - eps).epsilon(1e-14));
  const double k = omega * omega / g;
  CHECK(phase_argument(WavePhase::spatial, omega, theta, eps, t, eta, nu, g) ==
        Approx(omega * t - k * (2.0 * std::cos(theta) - std::sin(theta)) - eps).epsilon(1e-14));
}
