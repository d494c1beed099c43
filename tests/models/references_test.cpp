#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/models/references.hpp"

using namespace usv;

namespace {
void check_derivatives(const Reference& ref, double t) {
  const double h = 1e-5;
  const auto a = ref.at(t - h), b = ref.at(t + h), c = ref.at(t);
  for (int i = 0; i < 3; ++i) {
    CHECK((b.position[i] - a.position[i]) / (2 * h) == Approx(c.velocity[i]).margin(1e-8));
    CHECK((b.velocity[i] - a.velocity[i]) / (2 * h) == Approx(c.acceleration[i]).margin(1e-8));
  }
}
double wrap(double a) { return std::remainder(a, 2 * pi); }
}  // namespace

TEST_CASE("eq. (55) starts at (0, -3.76) heading along +x") {
  const EpicycleReference ref;
  const auto s = ref.at(0.0);
  CHECK(s.position[0] == Approx(0.0).margin(1e-15));
  CHECK(s.position[1] == Approx(-3.76));
  CHECK(s.position[2] == Approx(0.0).margin(1e-15));
  CHECK(s.velocity[0] == Approx(0.2 * (2.4 + 0.72)));
}

TEST_CASE("reference derivatives match finite differences of the reference itself") {
  const EpicycleReference epicycle;
  const CircleReference circle(CircleParameters{1.0, -2.0, 3.0, -0.2, 0.5});
  const StraightLineReference line(LineParameters{1.0, 2.0, 0.3, 0.7});
  for (double t : {0.0, 3.3, 26.2, 52.4, 100.0}) {
    check_derivatives(epicycle, t);
    check_derivatives(circle, t);
    check_derivatives(line, t);
  }
}

TEST_CASE("the heading of eq. (55) is continuous and points along the velocity") {
  const EpicycleReference ref;
  double previous = ref.at(0.0).position[2];
  double max_jump = 0.0;
  for (int k = 1; k <= 20000; ++k) {  // 200 s, through several full turns
    const auto s = ref.at(0.01 * k);
    max_jump = std::max(max_jump, std::abs(s.position[2] - previous));
    previous = s.position[2];
    const double along = std::atan2(s.velocity[1], s.velocity[0]);
    CHECK(wrap(s.position[2] - along) == Approx(0.0).margin(1e-12));
  }
  CHECK(max_jump < 0.01);
  CHECK(previous > 2 * pi * 3);  // it turned (0.12 rad/s * 200 s = 24 rad), without wrapping
}

TEST_CASE("a circle's heading is tangent to it and grows without wrapping") {
  const CircleReference ref(CircleParameters{0.0, 0.0, 2.0, 0.5, 0.0});
  const auto s = ref.at(40.0);
  CHECK(s.position[2] == Approx(0.5 * 40.0 + pi / 2));
  CHECK(wrap(s.position[2] - std::atan2(s.velocity[1], s.velocity[0])) == Approx(0.0).margin(1e-12));
}

TEST_CASE("an epicycle whose speed could vanish is refused") {
  const EpicycleParameters q_above_1{0.2, 1.0, 2.0, 1.0, 1.0};  // A2 w2 = 2 > A1 w1 = 1
  CHECK_THROWS_AS(EpicycleReference(q_above_1), std::invalid_argument);
}

TEST_CASE("each reference's struct has as its own defaults the ones it declares to the schema") {
  CHECK(parameter_texts(EpicycleParameters{}, "") == parameter_texts(default_parameters<EpicycleParameters>(), ""));
  CHECK(parameter_texts(CircleParameters{}, "") == parameter_texts(default_parameters<CircleParameters>(), ""));
  CHECK(parameter_texts(LineParameters{}, "") == parameter_texts(default_parameters<LineParameters>(), ""));
  // and a default epicycle is eq. (55) as the config's default writes it
  CHECK(default_parameters<EpicycleParameters>().w1 == 6.0 / 50.0);
}
