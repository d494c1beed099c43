// The chattering metrics against hand computations on known signals.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "usvtrack/studies/records/control_effort.hpp"

using namespace usv;

TEST_CASE("the total variation of tau is the sum of its jumps, computed by hand on a square wave and a ramp") {
  ControlEffortMeter meter(0.01, 2.0);
  // X: a square wave 0, 3, 0, 3, ... (each change 3); Y: a ramp of 0.5 a sample; N: constant.
  for (int k = 0; k < 11; ++k) meter.add(Vec3(k % 2 ? 3.0 : 0.0, 0.5 * k, -2.0));
  CHECK(meter.total_variation()[0] == Approx(30.0));
  CHECK(meter.total_variation()[1] == Approx(5.0));
  CHECK(meter.total_variation()[2] == 0.0);
}

TEST_CASE("the high-frequency fraction of two sines on the grid's bins is the faster one's share of their power") {
  const double dt = 0.01;
  ControlEffortMeter meter(dt, 2.0);
  const int n = 4096;
  // 0.5 Hz-ish and 10 Hz-ish, each on a bin of the 4096-sample segment (j / (n dt)).
  const double f_slow = 20.0 / (n * dt), f_fast = 400.0 / (n * dt);
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    meter.add(Vec3(3.0 * std::sin(2 * std::numbers::pi * f_slow * t) + 1.0 * std::sin(2 * std::numbers::pi * f_fast * t),
                   std::sin(2 * std::numbers::pi * f_slow * t), 5.0));
  }
  const auto f = meter.high_frequency_fraction();
  REQUIRE(f[0]);
  CHECK(*f[0] == Approx(1.0 / 10.0).margin(1e-9));  // 1^2 / (3^2 + 1^2)
  REQUIRE(f[1]);
  CHECK(*f[1] == Approx(0.0).margin(1e-12));
  CHECK_FALSE(f[2]);  // a constant has no power about its mean
}

TEST_CASE("the high-frequency fraction is empty above the Nyquist frequency and for too few samples") {
  ControlEffortMeter coarse(0.5, 2.0);  // Nyquist 1 Hz
  for (int k = 0; k < 100; ++k) coarse.add(Vec3(k % 2, 0, 0));
  CHECK_FALSE(coarse.high_frequency_fraction()[0]);
  ControlEffortMeter few(0.01, 2.0);
  for (int k = 0; k < 5; ++k) few.add(Vec3(k % 2, 0, 0));
  CHECK_FALSE(few.high_frequency_fraction()[0]);
}

TEST_CASE("the power spectrum of an impulse is flat and that of a constant is all at zero frequency") {
  std::vector<double> impulse(8, 0.0);
  impulse[0] = 2.0;
  for (double p : power_spectrum(impulse)) CHECK(p == Approx(4.0));
  const auto constant = power_spectrum(std::vector<double>(16, 1.0));
  CHECK(constant[0] == Approx(256.0));
  for (std::size_t j = 1; j < constant.size(); ++j) CHECK(constant[j] == Approx(0.0).margin(1e-20));
}
