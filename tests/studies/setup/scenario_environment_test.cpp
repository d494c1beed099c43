// The environment of a scenario ([current], [wind]): off, a run is the paper's to the bit; on, the
// kinetics take the relative velocity and the wind adds to disturbance.type's load.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "usvtrack/core/disturbance_sum.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/relative_velocity.hpp"
#include "usvtrack/models/environment/wind.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {
const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string current_wind = std::string(USVTRACK_SOURCE_DIR) + "/configs/current-wind.ini";

// nu_dot of eq. (1) in still water, as the loop computed it before there was a current.
Vec3 still_water(const Scenario& s, double t, const std::vector<double>& y, const Vec3& force) {
  RigidBodyTerms m;
  const Vec3 nu{y[3], y[4], y[5]};
  s.plant().evaluate(t, nu, m);
  return m.inertia.partialPivLu().solve(force - m.coriolis * nu - m.damping * nu);
}
}  // namespace

TEST_CASE("without a current or wind a paper scenario's loop is eq. (1) in still water to the bit") {
  const Scenario s(load_scenario_values(paper51, {}));
  CHECK(s.current() == nullptr);
  CHECK(dynamic_cast<const DisturbanceSum*>(&s.disturbance()) == nullptr);
  std::vector<double> y = s.initial_state(), ydot(y.size());
  y[3] = 0.3;
  y[4] = -0.1;
  y[5] = 0.2;
  for (double t : {0.0, 1.3, 7.9}) {
    LoopSample sample;
    REQUIRE(s.loop().evaluate(t, y.data(), ydot.data(), sample, nullptr, nullptr) == 0);
    const Vec3 expected = still_water(s, t, y, sample.tau_applied + sample.disturbance);
    for (int i = 0; i < 3; ++i) CHECK(ydot[3 + i] == expected[i]);  // exactly
  }
}

TEST_CASE("with a current and wind the loop takes the relative velocity and adds the wind to the waves") {
  const Scenario s(load_scenario_values(current_wind, {"simulation.duration=1"}));
  REQUIRE(s.current() != nullptr);
  const auto names = s.disturbance().signal_names();
  for (const char* name : {"wind_x", "wind_y", "wind_n", "wind_speed", "wind_angle", "ocean_current_u", "ocean_current_v",
                           "ocean_current_x", "ocean_current_y", "ocean_current_n"})
    CHECK(std::find(names.begin(), names.end(), name) != names.end());
  std::vector<double> y = s.initial_state(), ydot(y.size());
  y[5] = 0.1;
  const double t = 0.4;
  LoopSample sample;
  REQUIRE(s.loop().evaluate(t, y.data(), ydot.data(), sample, nullptr, nullptr) == 0);
  const Vec3 eta{y[0], y[1], y[2]}, nu{y[3], y[4], y[5]};
  const Vec3 expected = kinetics_in_current(s.plant(), t, eta, nu, sample.tau_applied + sample.disturbance,
                                            s.current()->at(t));
  for (int i = 0; i < 3; ++i) CHECK(ydot[3 + i] == Approx(expected[i]).epsilon(1e-14));
  // the disturbance is the waves' load plus the wind's, which is Blendermann's at the state
  const auto& sum = dynamic_cast<const DisturbanceSum&>(s.disturbance());
  const Vec3 waves = sum.parts()[0]->force(t, eta, nu);
  const Vec3 wind = WindDisturbance(s.settings().wind).force(t, eta, nu);
  for (int i = 0; i < 3; ++i) CHECK(sample.disturbance[i] == Approx(waves[i] + wind[i]).epsilon(1e-14));
  CHECK(wind.norm() > 0.0);
}

TEST_CASE("bad environment keys are refused naming the key, and keys that would act on nothing are named") {
  const auto refused = [](std::vector<std::string> overrides, const std::string& key) {
    CHECK_THROWS_WITH(Scenario(load_scenario_values(paper51, overrides)), Catch::Contains(key));
  };
  refused({"ocean_current.model=constant", "ocean_current.speed=-0.1"}, "ocean_current.speed");
  refused({"ocean_current.model=eddy"}, "ocean_current.model");
  refused({"ocean_current.model=gauss-markov", "ocean_current.speed=0.5"}, "ocean_current.speed");
  refused({"wind.speed=1", "wind.direction=360"}, "wind.direction");
  refused({"wind.speed=1", "wind.gust_frequency_min=5"}, "wind.gust_frequency_min");
  const auto unused = [](std::vector<std::string> overrides, const std::string& key) {
    return why_unused(scenario_schema(), load_scenario_values(paper51, overrides), key);
  };
  CHECK(unused({}, "wind.direction"));                                 // no wind
  CHECK_FALSE(unused({"wind.speed=1"}, "wind.direction"));
  CHECK(unused({"wind.speed=1", "wind.gust=none"}, "wind.gust_seed"));
  CHECK(unused({}, "ocean_current.speed"));                                  // no current
  CHECK(unused({"ocean_current.model=constant"}, "ocean_current.noise_seed"));           // a constant current draws nothing
  CHECK_FALSE(unused({"ocean_current.model=gauss-markov"}, "ocean_current.noise_seed"));
}
