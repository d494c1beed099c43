#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"

using namespace usv;

namespace {
// Section 5's initial errors: eta0 = [-1, -2, -pi/6], nu0 = 0, eta_d from eq. (55) at t = 0.
const Vec3 e0(-1.0, -2.0 + 3.76, -pi / 6);
const Vec3 w0(-0.2 * (2.4 + 0.72), 0.0, -(0.12 - 0.3 * 0.72 / 1.3));

ManifoldParameters paper(double T) {
  ManifoldParameters p;
  p.predefined_time = p.settling_time = T;
  return p;
}
}  // namespace

TEST_CASE("eq. (41) for T = T_c = 3 s gives the paper's printed a within 0.5%") {
  const PredefinedTimeManifold m(paper(3.0), e0, w0);
  const Vec3 printed_a(2.8718, 3.1099, 1.8146);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(m.solution().a[i] / printed_a[i] - 1.0) < 0.005);
  // The printed chi = [-0.0799, 0.0904, -0.0248] has the opposite sign (errors as eta_d - eta).
  const Vec3 printed_chi(-0.0799, 0.0904, -0.0248);
  for (int i = 0; i < 3; ++i) {
    CHECK(sign(m.solution().chi[i]) == -sign(printed_chi[i]));
    CHECK(std::abs(std::abs(m.solution().chi[i]) / std::abs(printed_chi[i]) - 1.0) < 0.02);
  }
}

TEST_CASE("eq. (41) for T = 1 s has only large-chi solutions") {
  const PredefinedTimeManifold m(paper(1.0), e0, w0);
  CHECK(m.solution().chi[0] == Approx(5.41).epsilon(0.005));
  CHECK(m.solution().chi[1] == Approx(-8.01).epsilon(0.005));
  CHECK(m.solution().chi[2] == Approx(2.34).epsilon(0.005));
  CHECK(m.solution().a[0] == Approx(12.3).epsilon(0.005));
}

TEST_CASE("the solved a and chi put the initial state on the manifold: s(0) = 0") {
  for (double T : {1.0, 2.0, 3.0, 5.0}) {
    const PredefinedTimeManifold m(paper(T), e0, w0);
    const ManifoldSample s = m.evaluate(0.0, e0, w0);
    CHECK(s.s.norm() < 1e-9);
    // and Theorem 2's settling time for the solved a is T_c
    for (int i = 0; i < 3; ++i) CHECK(m.solution().predicted_T0[i] == Approx(T).epsilon(1e-9));
  }
}

TEST_CASE("eq. (41) without a solution is reported naming the DOF") {
  try {
    PredefinedTimeManifold m(paper(0.05), e0, w0);
    FAIL("a solution was reported for T = 0.05 s");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("eq. (41) has no solution for DOF") != std::string::npos);
  }
}

TEST_CASE("Gamma(t) of eq. (27) has the derivatives the controller uses and vanishes smoothly at T") {
  const PredefinedTimeManifold m(paper(2.0), e0, w0);
  const double h = 1e-6;
  for (double t : {0.0 + 2 * h, 0.5, 1.2, 1.9}) {
    const auto a = m.gamma(t - h), b = m.gamma(t + h), c = m.gamma(t);
    for (int i = 0; i < 3; ++i) {
      CHECK((b.value[i] - a.value[i]) / (2 * h) == Approx(c.rate[i]).margin(1e-6));
      CHECK((b.rate[i] - a.rate[i]) / (2 * h) == Approx(c.acceleration[i]).margin(1e-5));
    }
  }
  const auto near_T = m.gamma(2.0 - 1e-3), at_T = m.gamma(2.0);
  CHECK(near_T.value.norm() < 1e-10);
  CHECK(near_T.acceleration.norm() < 1e-5);
  CHECK(at_T.value.norm() == 0.0);
  // Gamma(0) and Gamma_dot(0) as written under eq. (41)
  const auto g0 = m.gamma(0.0);
  const double T = 2.0, kappa = 0.008, delta = 4.1;
  const Vec3 chi = m.solution().chi;
  CHECK((g0.value - std::pow(T, delta) * std::exp(-kappa / T) * chi).norm() < 1e-12);
  CHECK((g0.rate + std::pow(T, delta - 1) * std::exp(-kappa / T) * (delta + kappa / T) * chi).norm() < 1e-12);
}
