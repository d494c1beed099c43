// The [current] section's models: a constant current, and the Gauss-Markov current drawn at knots with
// its smooth interpolant (models/environment/ocean_current.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/environment/ocean_current.hpp"

using namespace usv;

namespace {
CurrentParameters varying(std::uint64_t seed = 1) {
  CurrentParameters p;
  p.model = CurrentModel::gauss_markov;
  p.speed = 0.1;
  p.speed_noise = 1e-4;  // stationary sd sqrt(1e-4 * 20 / 2) = 0.0316 m/s
  p.speed_min = 0.05;
  p.speed_max = 0.15;
  p.seed = seed;
  return p;
}
}  // namespace

TEST_CASE("a constant current flows at its speed towards its direction, north-east-down") {
  CurrentParameters p;
  p.model = CurrentModel::constant;
  p.speed = 0.2;
  p.direction = 90.0;  // east
  const auto c = make_current(p);
  REQUIRE(c);
  const CurrentSample s = c->at(7.0);
  CHECK(s.velocity[0] == Approx(0.0).margin(1e-16));
  CHECK(s.velocity[1] == Approx(0.2));
  CHECK(s.acceleration.norm() == 0.0);
  CHECK_FALSE(make_current(CurrentParameters{}));  // model none: still water
}

TEST_CASE("a Gauss-Markov current is the same for the same seed whatever the order it is asked in") {
  const GaussMarkovCurrent forward(varying()), backward(varying()), other(varying(2));
  const double late = backward.at(80.0).velocity[0];  // draws the knots up to 80 s first
  for (double t = 0.0; t <= 80.0; t += 0.37) CHECK(forward.at(t).velocity == backward.at(t).velocity);
  CHECK(forward.at(80.0).velocity[0] == late);
  CHECK(other.at(40.0).velocity != forward.at(40.0).velocity);
}

TEST_CASE("a Gauss-Markov current stays inside its bounds and its rate is the derivative of its velocity") {
  const auto p = varying();
  const GaussMarkovCurrent c(p);
  double highest = 0.0, lowest = 1.0, largest_angle = 0.0;
  for (double t = 0.0; t < 2000.0; t += 0.1) {
    const Vec3 v = c.at(t).velocity;
    const double speed = v.head<2>().norm();
    highest = std::max(highest, speed);
    lowest = std::min(lowest, speed);
    largest_angle = std::max(largest_angle, std::abs(std::atan2(v[1], v[0])));
  }
  CHECK(highest <= p.speed_max + 1e-15);
  CHECK(lowest >= p.speed_min - 1e-15);
  CHECK(highest > 0.13);  // it does vary
  CHECK(largest_angle <= p.direction_range * pi / 180.0 + 1e-12);
  // the rate, also across a knot (t = 15 s), against a central difference
  for (double t : {3.3, 14.9999, 15.0, 15.0001, 27.8}) {
    const double h = 1e-6;
    const Vec3 fd = (c.at(t + h).velocity - c.at(t - h).velocity) / (2 * h);
    const Vec3 rate = c.at(t).acceleration;
    for (int i = 0; i < 2; ++i) CHECK(rate[i] == Approx(fd[i]).margin(1e-7));
  }
}

TEST_CASE("the Gauss-Markov knots have the process's stationary variance and correlation") {
  // x_dot = -x/T + w, intensity q: variance q T / 2, lag-h correlation e^{-h/T}; no bound reached
  const double T = 5.0, q = 2.0, h = 1.0;
  GaussMarkovKnots knots(T, q, h, -1e9, 1e9);
  CHECK(knots.stationary_sd() == Approx(std::sqrt(q * T / 2)));
  std::mt19937_64 engine(7);
  const auto normal = [&engine] {
    const double u1 = static_cast<double>(engine() >> 11) * 0x1.0p-53, u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * pi * u2);
  };
  const int n = 40000;
  for (int i = 0; i < n; ++i) knots.push(normal());
  double sum = 0.0, sum2 = 0.0, lag = 0.0, x = 0.0, dx = 0.0, previous = 0.0;
  for (int k = 100; k < n; ++k) {
    knots.value(k * h, x, dx);
    sum += x;
    sum2 += x * x;
    if (k > 100) lag += x * previous;
    previous = x;
  }
  const double m = n - 100, variance = sum2 / m - (sum / m) * (sum / m);
  CHECK(variance == Approx(q * T / 2).epsilon(0.05));
  CHECK(lag / (m - 1) / variance == Approx(std::exp(-h / T)).epsilon(0.05));
}

TEST_CASE("a Gauss-Markov current whose speed lies outside its bounds or whose knots are too sparse is refused") {
  auto p = varying();
  p.speed = 0.2;  // above speed_max 0.15
  CHECK_THROWS_WITH(p.check("ocean_current."), Catch::Contains("ocean_current.speed") && Catch::Contains("speed_max"));
  p = varying();
  p.interval = 30.0;  // above the time constants of 20 s
  CHECK_THROWS_WITH(p.check("ocean_current."), Catch::Contains("ocean_current.interval") && Catch::Contains("20"));
  p.model = CurrentModel::constant;  // the knots act only on a varying current
  CHECK_NOTHROW(p.check("ocean_current."));
}
