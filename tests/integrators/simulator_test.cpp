#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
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

namespace {

// Appends its name to a shared log at every sample and event, and asks to stop once it has seen
// stop_after samples (never, by default).
class LoggingObserver final : public SimulationObserver {
 public:
  LoggingObserver(std::string name, std::vector<std::string>& log, std::size_t stop_after = 0)
      : name_(std::move(name)), log_(log), stop_after_(stop_after) {}
  void on_sample(double, const double*) override {
    log_.push_back(name_ + " sample");
    ++samples;
  }
  void on_event(const EventRecord& e, const double*) override { log_.push_back(name_ + " " + e.name); }
  bool stop_requested() const override { return stop_after_ > 0 && samples >= stop_after_; }
  std::size_t samples = 0;

 private:
  std::string name_;
  std::vector<std::string>& log_;
  std::size_t stop_after_;
};

}  // namespace

TEST_CASE("every observer of a simulation sees the same samples and events, one after the other in list order") {
  for (auto method : {IntegrationMethod::bdf, IntegrationMethod::rk4}) {
    INFO(method_name(method));
    SolverOptions opt;
    opt.method = method;
    opt.fixed_step = 1e-3;
    Recorder first, second;
    std::vector<std::string> log;
    LoggingObserver a("a", log), b("b", log);
    const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.5}, opt, {&first, &a, &second, &b});
    REQUIRE(result.completed);
    REQUIRE(first.times.size() == 21);
    CHECK(second.times == first.times);
    CHECK(second.values == first.values);
    REQUIRE(first.event_times.size() == result.events.size());
    REQUIRE(result.events.size() == 2);  // y falls through zero at pi/2 and 5 pi/2
    CHECK(second.event_times == first.event_times);
    CHECK(second.event_values == first.event_values);
    // a and b take turns: a sees each sample and event just before b does.
    REQUIRE(log.size() == 2 * (21 + 2));
    for (std::size_t k = 0; k < log.size(); k += 2) {
      CHECK(log[k].substr(0, 2) == "a ");
      CHECK(log[k + 1] == "b" + log[k].substr(1));
    }
  }
}

TEST_CASE("a stop asked by any one of the observers ends the run at the next step, for all of them") {
  for (std::size_t asking : {0u, 1u}) {
    INFO("observer " << asking << " asks");
    SolverOptions opt;
    std::vector<std::string> log;
    LoggingObserver a("a", log, asking == 0 ? 5 : 0), b("b", log, asking == 1 ? 5 : 0);
    const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.1}, opt, {&a, &b});
    CHECK(result.interrupted);
    CHECK_FALSE(result.completed);
    CHECK_FALSE(result.failure);
    CHECK(a.samples == 5);
    CHECK(b.samples == 5);
    CHECK(result.t_final < 1.0);
  }
}

TEST_CASE("no observer, one or a list of one run the same simulation, and a null observer in a list is refused") {
  SolverOptions opt;
  Recorder alone, listed;
  const auto none = simulate(oscillator, {1.0, 0.0}, {0.0, 5.0, 0.25}, opt);
  const auto one = simulate(oscillator, {1.0, 0.0}, {0.0, 5.0, 0.25}, opt, &alone);
  const auto list = simulate(oscillator, {1.0, 0.0}, {0.0, 5.0, 0.25}, opt, SimulationObservers{&listed});
  CHECK(one.y_final == none.y_final);
  CHECK(list.y_final == none.y_final);
  CHECK(list.stats.steps == none.stats.steps);
  CHECK(listed.times == alone.times);
  CHECK(listed.values == alone.values);
  CHECK_THROWS_AS(simulate(oscillator, {1.0, 0.0}, {0.0, 5.0, 0.25}, opt, {&alone, nullptr}), std::invalid_argument);
}

TEST_CASE("a simulation reports the CPU time of its thread beside its wall-clock time") {
  SolverOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  const auto result = simulate(oscillator, {1.0, 0.0}, {0.0, 200.0, 0.0}, opt);
  REQUIRE(result.completed);
  CHECK(result.stats.cpu_s > 0.0);
  CHECK(result.stats.cpu_s <= result.stats.wall_s + 1e-3);  // one thread cannot use more CPU than time passed
}
