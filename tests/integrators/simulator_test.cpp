#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/integrators/test_systems.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/integrators/simulator.hpp"

using namespace usv;
using namespace usv::test_systems;

namespace {

// One witness function: y itself (falling zeros at pi/2 + 2 k pi).
const Oscillator oscillator({{"y_zero", Crossing::falling}});

// Returns NaN once t passes a threshold.
class Faulty final : public OdeSystem {
 public:
  std::size_t size() const override { return 1; }
  int rhs(double t, const double* y, double* ydot) const override {
    ydot[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -y[0];
    return std::isfinite(ydot[0]) ? rhs_ok : rhs_recoverable;
  }
};

}  // namespace

TEST_CASE("CVODE reproduces a known solution within its tolerance, with BDF and with Adams") {
  for (auto method : {IntegrationMethod::bdf, IntegrationMethod::adams}) {
    SolverOptions opt;
    opt.method = method;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    Recorder rec;
    const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.5}, opt, &rec);
    REQUIRE(result.completed);
    REQUIRE(rec.times.size() == 21);
    for (std::size_t k = 0; k < rec.times.size(); ++k) {
      CHECK(rec.times[k] == Approx(0.5 * k));
      CHECK(rec.values[k] == Approx(std::cos(rec.times[k])).margin(1e-7));
    }
    CHECK(result.stats.steps > 0);
    CHECK(result.stats.rhs_evals >= result.stats.steps);
  }
}

TEST_CASE("witness functions are located by rootfinding in the requested direction") {
  SolverOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.0}, opt);
  // cos t falls through zero at pi/2 and 5 pi/2 only (rises at 3 pi/2, which is not asked for)
  REQUIRE(result.events.size() == 2);
  CHECK(result.events[0].time == Approx(pi / 2).margin(1e-8));
  CHECK(result.events[1].time == Approx(5 * pi / 2).margin(1e-8));
  CHECK(result.events[0].direction == -1);
}

TEST_CASE("a time event is integrated to exactly and the solver restarts past the switch") {
  const double t_switch = 1.2345678;
  SolverOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  Recorder rec;
  const auto result = simulate(Switched(t_switch), {0.0}, {0.0, 2 * t_switch, 0.0}, opt, &rec);
  REQUIRE(result.completed);
  REQUIRE(result.events.size() == 1);
  CHECK(result.events[0].name == "switch");
  CHECK(std::abs(result.events[0].time - t_switch) < 1e-9);
  CHECK(result.stats.restarts == 1);
  CHECK(result.y_final[0] == Approx(0.0).margin(1e-9));
}

TEST_CASE("two time events at the same time are both reported, each with its restart, and the run goes on") {
  // A second stop time where the solver stands would be refused: both are taken at once.
  SolverOptions opt;
  Recorder rec;
  const auto result = simulate(TwoEventsAtOnce{}, {0.0}, {0.0, 1.0, 0.1}, opt, &rec);
  REQUIRE(result.completed);
  REQUIRE(result.events.size() == 2);
  CHECK(result.events[0].name == "first");
  CHECK(result.events[1].name == "second");
  CHECK(result.events[0].time == 0.5);
  CHECK(result.events[1].time == 0.5);
  CHECK(result.stats.restarts == 2);
  CHECK(rec.times.size() == 11);
  CHECK(result.y_final[0] == Approx(1.0).margin(1e-9));
}

TEST_CASE("a time event within rounding of an output time neither fails nor loses a sample") {
  // 140 * 0.01 = 1.4000000000000001 lies one rounding step past the event at 1.4.
  SolverOptions opt;
  Recorder rec;
  const auto result = simulate(Switched(1.4), {0.0}, {0.0, 2.0, 0.01}, opt, &rec);
  REQUIRE(result.completed);
  CHECK(rec.times.size() == 201);
  CHECK(result.y_final[0] == Approx(0.8).margin(1e-9));
}

TEST_CASE("output samples do not shorten the solver's steps") {
  SolverOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  const auto coarse = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.0}, opt);
  const auto dense = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.001}, opt);
  CHECK(dense.stats.steps == coarse.stats.steps);
}

TEST_CASE("a right-hand side that returns NaN ends the run as failed with the CVODE code, time and state") {
  SolverOptions opt;
  const auto result = simulate(Faulty{}, {1.0}, {0.0, 2.0, 0.1}, opt);
  CHECK_FALSE(result.completed);
  REQUIRE(result.failure);
  CHECK(result.failure->code < 0);
  CHECK(!result.failure->flag_name.empty());
  CHECK(result.failure->time <= 0.5 + 1e-6);
  REQUIRE(result.failure->state.size() == 1);
  CHECK(std::isfinite(result.failure->state[0]));
}

TEST_CASE("too little work allowed is reported as CV_TOO_MUCH_WORK") {
  SolverOptions opt;
  opt.max_steps = 3;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 100.0, 0.0}, opt);
  REQUIRE(result.failure);
  CHECK(result.failure->flag_name == "CV_TOO_MUCH_WORK");
}
