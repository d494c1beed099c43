#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "models/thruster_dynamics.hpp"

using namespace usv;

TEST_CASE("the thruster lag relaxes toward the saturated command at rate (target - tau_a) / T_a") {
  ThrusterDynamicsParameters p;
  p.saturation = SaturationShape::clip;
  p.limits = Vec3(50, 50, 30);
  p.time_constant = 0.2;
  const ThrusterDynamics thrusters(p);
  double state[3];
  thrusters.initial_state(state);
  CHECK(state[0] == 0.0);
  double rate[3];
  const Vec3 applied = thrusters.apply(Vec3(10, -500, 3), state, rate);
  CHECK(applied == Vec3::Zero());  // the thrusters start idle
  CHECK(rate[0] == Approx(10 / 0.2));
  CHECK(rate[1] == Approx(-50 / 0.2));  // toward the clipped command, not the commanded -500
  CHECK(rate[2] == Approx(3 / 0.2));
  const double held[3] = {10, -50, 3};
  thrusters.apply(Vec3(10, -500, 3), held, rate);
  CHECK(rate[0] == 0.0);
  CHECK(rate[1] == 0.0);
  CHECK(thrusters.limits() == Vec3(50, 50, 30));
}

TEST_CASE("a rate limit caps |d tau_a / dt| per axis and an exact first-order response reaches 63% in T_a") {
  ThrusterDynamicsParameters p;
  p.time_constant = 0.1;
  p.rate_limit = Vec3(100, 1e9, 20);
  const ThrusterDynamics thrusters(p);
  const double idle[3] = {0, 0, 0};
  double rate[3];
  thrusters.apply(Vec3(1000, 1, -1000), idle, rate);
  CHECK(rate[0] == 100.0);
  CHECK(rate[1] == Approx(10.0));
  CHECK(rate[2] == -20.0);
  CHECK_FALSE(std::isfinite(thrusters.limits()[0]));  // no saturation

  // Explicit Euler on the lag with a tiny step: tau_a(T_a) = 1 - 1/e of a unit step.
  double tau[3] = {0, 0, 0};
  ThrusterDynamicsParameters q;
  q.time_constant = 0.5;
  const ThrusterDynamics lag(q);
  const double dt = 1e-5;
  for (int k = 0; k < 50000; ++k) {
    lag.apply(Vec3(1, 1, 1), tau, rate);
    for (int i = 0; i < 3; ++i) tau[i] += dt * rate[i];
  }
  CHECK(tau[0] == Approx(1.0 - std::exp(-1.0)).epsilon(1e-4));
}

TEST_CASE("thruster dynamics refuse a time constant or a rate limit that is not positive") {
  ThrusterDynamicsParameters p;
  p.time_constant = 0.0;
  CHECK_THROWS_AS(ThrusterDynamics(p), std::invalid_argument);
  p.time_constant = 0.1;
  p.rate_limit = Vec3(1, 0, 1);
  CHECK_THROWS_AS(ThrusterDynamics(p), std::invalid_argument);
}
