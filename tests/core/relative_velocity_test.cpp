// The kinetics in a current (core/relative_velocity.hpp) on Cybership II, against hand computations
// and Fossen's Property 10.1 for an irrotational constant current.
#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/relative_velocity.hpp"
#include "usvtrack/models/cybership2.hpp"
#include "usvtrack/models/environment/ocean_current.hpp"

using namespace usv;

namespace {
CurrentSample constant_current(double speed, double direction_rad) {
  return ConstantCurrent(speed, direction_rad).at(0.0);
}
// d11 of eq. (5) at surge speed u, by hand from Skjetne's parameters.
double surge_damping(double u) { return 0.72253 + 1.32742 * std::abs(u) + 5.86643 * u * u; }
}  // namespace

TEST_CASE("a vessel drifting with the current has no relative velocity, no damping force and no acceleration") {
  const CybershipII plant;
  // 0.2 m/s towards 30 degrees, the vessel heading 30 degrees at the current's velocity: nu_r = 0.
  const double beta = pi / 6.0;
  const CurrentSample c = constant_current(0.2, beta);
  const Vec3 eta{1.0, 2.0, beta}, nu{0.2, 0.0, 0.0};
  const BodyCurrent b = body_current(c, eta[2], nu[2]);
  CHECK(b.velocity[0] == Approx(0.2).margin(1e-15));
  CHECK(b.velocity[1] == Approx(0.0).margin(1e-15));
  const Vec3 nu_dot = kinetics_in_current(plant, 0.0, eta, nu, Vec3::Zero(), c);
  CHECK(nu_dot.norm() < 1e-15);
  // What the current does compared with still water is the still-water damping it spares: d11(0.2) 0.2 in surge.
  const Vec3 load = current_load(plant, 0.0, eta, nu, c);
  CHECK(load[0] == Approx(surge_damping(0.2) * 0.2).epsilon(1e-12));
  CHECK(load[0] == Approx(0.24453424).epsilon(1e-12));
}

TEST_CASE("a vessel at rest in a current is dragged along by the damping of the relative velocity") {
  const CybershipII plant;
  const CurrentSample c = constant_current(0.2, 0.0);  // towards north, the vessel heading north at rest
  const Vec3 eta{0.0, 0.0, 0.0}, nu = Vec3::Zero();
  const Vec3 nu_dot = kinetics_in_current(plant, 0.0, eta, nu, Vec3::Zero(), c);
  // (m - X_udot) u_dot = d11(0.2) 0.2: 25.8 kg, 0.24453424 N
  CHECK(nu_dot[0] == Approx(0.24453424 / 25.8).epsilon(1e-12));
  CHECK(nu_dot[1] == Approx(0.0).margin(1e-15));
  CHECK(nu_dot[2] == Approx(0.0).margin(1e-15));
  CHECK(current_load(plant, 0.0, eta, nu, c)[0] == Approx(0.24453424).epsilon(1e-12));
}

TEST_CASE("in an irrotational constant current the general form is M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = tau") {
  // The property needs one rigid-body mass in surge and sway: eq. (56) varies m11 and m22 apart, and
  // with it the two forms differ (by (f_m11 - f_m22) m r v_c in surge), so the plant here is unvaried.
  const CybershipII plant;
  const CurrentSample c = constant_current(0.15, 2.0);
  const double t = 3.7;
  const Vec3 eta{0.5, -1.0, 0.9}, nu{0.3, -0.1, 0.25}, tau{4.0, -2.0, 1.5};
  const Vec3 nu_dot = kinetics_in_current(plant, t, eta, nu, tau, c);
  const BodyCurrent b = body_current(c, eta[2], nu[2]);
  const Vec3 nu_r = nu - b.velocity;
  const Vec3 nu_r_dot = nu_dot - b.acceleration;
  RigidBodyTerms at_r;
  plant.evaluate(t, nu_r, at_r);
  const Vec3 lhs = at_r.inertia * nu_r_dot + at_r.coriolis * nu_r + at_r.damping * nu_r;
  for (int i = 0; i < 3; ++i) CHECK(lhs[i] == Approx(tau[i]).epsilon(1e-12));
}

TEST_CASE("with no current the relative-velocity form is the still-water kinetics of eq. (1)") {
  const CybershipII plant(CybershipParameters{}, ParameterVariation{true, 0.2});
  const Vec3 eta{0.0, 0.0, -0.4}, nu{0.4, 0.2, -0.3}, force{10.0, 5.0, -3.0};
  const double t = 12.5;
  RigidBodyTerms m;
  plant.evaluate(t, nu, m);
  const Vec3 still = m.inertia.partialPivLu().solve(force - m.coriolis * nu - m.damping * nu);
  const Vec3 relative = kinetics_in_current(plant, t, eta, nu, force, CurrentSample{});
  for (int i = 0; i < 3; ++i) CHECK(relative[i] == Approx(still[i]).epsilon(1e-13));
  CHECK(current_load(plant, t, eta, nu, CurrentSample{}).norm() < 1e-13);
}

TEST_CASE("the current's body-frame rate is the rotation of the vessel under it") {
  // d/dt R(psi)^T v_c = -S(r) R(psi)^T v_c: [r v_c, -r u_c, 0], by a central difference in psi
  const CurrentSample c = constant_current(0.3, 1.1);
  const double psi = 0.4, r = 0.7, h = 1e-6;
  const Vec3 rate = body_current(c, psi, r).acceleration;
  const Vec3 fd = (body_current(c, psi + r * h, r).velocity - body_current(c, psi - r * h, r).velocity) / (2 * h);
  for (int i = 0; i < 3; ++i) CHECK(rate[i] == Approx(fd[i]).margin(1e-9));
}
