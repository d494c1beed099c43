#include <catch2/catch.hpp>

#include <arkode/arkode.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tests/integrators/test_systems.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/integrators/arkode_erk_solver.hpp"
#include "usvtrack/integrators/simulator.hpp"

using namespace usv;
using namespace usv::test_systems;

namespace {

// y' = y cos t: y = exp(sin t). Non-autonomous and nonlinear in t, smooth.
class ExpSine final : public OdeSystem {
 public:
  std::size_t size() const override { return 1; }
  int rhs(double t, const double* y, double* ydot) const override {
    ydot[0] = y[0] * std::cos(t);
    return rhs_ok;
  }
};

// Witness y (falling zeros at pi/2 + 2 k pi) and y' (either direction).
const Oscillator oscillator({{"y_zero", Crossing::falling}, {"ydot_zero", Crossing::either}});

// y' = -y until t passes 0.5, then NaN, flagged as the given code (or not flagged at all).
class NanAfterHalf final : public OdeSystem {
 public:
  explicit NanAfterHalf(int code) : code_(code) {}
  std::size_t size() const override { return 1; }
  int rhs(double t, const double* y, double* ydot) const override {
    if (t <= 0.5) {
      ydot[0] = -y[0];
      return rhs_ok;
    }
    ydot[0] = std::numeric_limits<double>::quiet_NaN();
    return code_;
  }

 private:
  int code_;
};

SolverOptions rk4_options(double step) {
  SolverOptions o;
  o.method = IntegrationMethod::rk4;
  o.fixed_step = step;
  return o;
}

struct ExpSineErrors {
  double final_error;
  double grid_error;  // max over the output samples
};

ExpSineErrors exp_sine_errors(double step) {
  Recorder rec;
  const auto r = simulate(ExpSine{}, {1.0}, {0.0, 10.0, 0.001}, rk4_options(step), &rec);
  REQUIRE(r.completed);
  // Output samples fall inside the steps (0.001 s apart), where the interpolant works.
  ExpSineErrors e{std::abs(r.y_final[0] - std::exp(std::sin(10.0))), 0.0};
  for (std::size_t k = 0; k < rec.times.size(); ++k)
    e.grid_error = std::max(e.grid_error, std::abs(rec.values[k] - std::exp(std::sin(rec.times[k]))));
  return e;
}

}  // namespace

TEST_CASE("RK4 is fourth order: halving the step divides the error by about 16, at the end and on the output grid") {
  const auto coarse = exp_sine_errors(0.04);
  const auto medium = exp_sine_errors(0.02);
  const auto fine = exp_sine_errors(0.01);
  // 2^4 = 16; the leading term dominates at these steps, so each ratio lies within 15% of it.
  CHECK(coarse.final_error / medium.final_error == Approx(16.0).epsilon(0.15));
  CHECK(medium.final_error / fine.final_error == Approx(16.0).epsilon(0.15));
  // The cubic Hermite interpolant is fourth order as well, so the samples between steps keep the order.
  CHECK(coarse.grid_error / medium.grid_error == Approx(16.0).epsilon(0.15));
  CHECK(medium.grid_error / fine.grid_error == Approx(16.0).epsilon(0.15));
  CHECK(fine.grid_error < 1e-7);
}

TEST_CASE("RK4 spends four right-hand-side evaluations per step, reusing the end slope as the next first stage") {
  // Three would mean the end slope was copied from the last stage (ARKODE's first-same-as-last
  // shortcut, wrong for this table: integrators/arkode_erk_solver.cpp), and the order would be 3.
  const auto r = simulate(ExpSine{}, {1.0}, {0.0, 1.0, 0.1}, rk4_options(0.01));
  REQUIRE(r.completed);
  CHECK(r.stats.steps == 100);
  CHECK(r.stats.rhs_evals == 4 * r.stats.steps + 1);
  CHECK(r.stats.last_step == Approx(0.01));
  CHECK(r.t_final == 1.0);
}

TEST_CASE("the ARKODE RK4 stepper stops exactly on its stop time, with only the step that crosses it shortened") {
  const ExpSine system;
  ArkodeErkSolver solver(system, 0.0, {1.0}, rk4_options(0.1));
  solver.set_stop_time(0.95);
  double t = 0.0;
  // The stop time comes before tout: ARKODE returns there, not at tout.
  CHECK(solver.advance(2.0, t) == step_stop_time);
  CHECK(t == 0.95);
  const auto st = solver.stats();
  CHECK(st.steps == 10);
  CHECK(st.last_step == Approx(0.05).epsilon(1e-12));
  CHECK(solver.y()[0] == Approx(std::exp(std::sin(0.95))).epsilon(1e-6));
}

TEST_CASE("RK4 lands exactly on a time event by shortening the one step that crosses it") {
  const double t_switch = 1.2345678;
  Recorder rec;
  const auto r = simulate(Switched(t_switch), {0.0}, {0.0, 2 * t_switch, 0.0}, rk4_options(0.1), &rec);
  REQUIRE(r.completed);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].name == "switch");
  CHECK(r.events[0].time == t_switch);
  CHECK(r.events[0].direction == 0);
  CHECK(r.stats.restarts == 1);
  // 12 full steps and one of 0.0345678 on each side; only that one is shortened.
  CHECK(r.stats.steps == 26);
  // y' is piecewise constant, which RK4 integrates exactly when no stage straddles the switch.
  REQUIRE(rec.event_values.size() == 1);
  CHECK(rec.event_values[0] == Approx(t_switch).margin(1e-13));
  CHECK(r.y_final[0] == Approx(0.0).margin(1e-13));
  CHECK(r.t_final == 2 * t_switch);
}

TEST_CASE("RK4 samples inside the step that ends on a time event come from the right-hand side before the switch") {
  // Step 0.1, samples every 0.01: the samples at 1.21, 1.22 and 1.23 fall inside the shortened
  // step [1.2, 1.2345678]. y = t there exactly if the step's end slope is the one before the switch.
  const double t_switch = 1.2345678;
  Recorder rec;
  const auto r = simulate(Switched(t_switch), {0.0}, {0.0, 2 * t_switch, 0.01}, rk4_options(0.1), &rec);
  REQUIRE(r.completed);
  std::size_t inside = 0;
  for (std::size_t k = 0; k < rec.times.size(); ++k) {
    const double t = rec.times[k];
    CHECK(rec.values[k] == Approx(t < t_switch ? t : 2 * t_switch - t).margin(1e-13));
    if (t > 1.2 + 1e-9 && t < t_switch) ++inside;
  }
  CHECK(inside == 3);
}

TEST_CASE("two RK4 time events at the same time are both reported and take no step between them") {
  const auto r = simulate(TwoEventsAtOnce{}, {0.0}, {0.0, 1.0, 0.1}, rk4_options(0.1));
  REQUIRE(r.completed);
  REQUIRE(r.events.size() == 2);
  CHECK(r.events[0].time == 0.5);
  CHECK(r.events[1].time == 0.5);
  CHECK(r.stats.restarts == 2);
  CHECK(r.stats.steps == 10);
  CHECK(r.y_final[0] == Approx(1.0).margin(1e-14));
}

TEST_CASE("an RK4 time event within rounding of an output time neither fails nor loses a sample") {
  // 140 * 0.01 = 1.4000000000000001 lies one rounding step past the event at 1.4.
  Recorder rec;
  const auto r = simulate(Switched(1.4), {0.0}, {0.0, 2.0, 0.01}, rk4_options(0.003), &rec);
  REQUIRE(r.completed);
  REQUIRE(rec.times.size() == 201);
  for (std::size_t k = 0; k < rec.times.size(); ++k) {
    const double t = rec.times[k];
    CHECK(rec.values[k] == Approx(t < 1.4 ? t : 2.8 - t).margin(1e-12));
  }
  CHECK(r.y_final[0] == Approx(0.8).margin(1e-12));
}

TEST_CASE("RK4 locates witness crossings on the interpolant, in the requested directions, to O(h^4)") {
  auto crossings = [](double step) {
    const auto r = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.0}, rk4_options(step));
    REQUIRE(r.completed);
    return r.events;
  };
  const auto events = crossings(0.05);
  std::vector<EventRecord> y_zero, ydot_zero;
  for (const auto& e : events) (e.name == "y_zero" ? y_zero : ydot_zero).push_back(e);
  // cos t falls through zero at pi/2 and 5 pi/2 (it rises at 3 pi/2, not asked for).
  REQUIRE(y_zero.size() == 2);
  CHECK(y_zero[0].direction == -1);
  CHECK(y_zero[0].time == Approx(pi / 2).margin(1e-6));
  CHECK(y_zero[1].time == Approx(5 * pi / 2).margin(1e-6));
  // -sin t crosses zero at pi (rising), 2 pi (falling), 3 pi (rising): both directions reported.
  REQUIRE(ydot_zero.size() == 3);
  CHECK(ydot_zero[0].direction == 1);
  CHECK(ydot_zero[1].direction == -1);
  CHECK(ydot_zero[2].direction == 1);
  for (int k = 0; k < 3; ++k) CHECK(ydot_zero[k].time == Approx((k + 1) * pi).margin(1e-6));
  // Events come in time order.
  for (std::size_t k = 1; k < events.size(); ++k) CHECK(events[k].time >= events[k - 1].time);

  // The location error follows the solution's: about 16 times smaller at half the step.
  const double coarse = std::abs(crossings(0.2)[0].time - pi / 2);
  const double fine = std::abs(crossings(0.1)[0].time - pi / 2);
  CHECK(fine < coarse / 8.0);
}

TEST_CASE("RK4 output samples change neither the steps nor the solution") {
  Recorder dense_rec;
  const auto coarse = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.0}, rk4_options(0.0137));
  const auto dense = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.001}, rk4_options(0.0137), &dense_rec);
  CHECK(dense.stats.steps == coarse.stats.steps);
  CHECK(dense.stats.rhs_evals == coarse.stats.rhs_evals);
  CHECK(dense.y_final == coarse.y_final);
  REQUIRE(dense_rec.times.size() == 10001);
  for (std::size_t k = 0; k < dense_rec.times.size(); k += 250) {
    CHECK(dense_rec.times[k] == Approx(0.001 * static_cast<double>(k)));
    CHECK(dense_rec.values[k] == Approx(std::cos(dense_rec.times[k])).margin(1e-7));
  }
  CHECK(dense_rec.times.back() == 10.0);
}

TEST_CASE("an RK4 run whose right-hand side fails ends as failed with its code, time and last finite state") {
  struct Case {
    int rhs_code;
    int expected_code;
    const char* expected_name;
  };
  // ERKStep has no retry for a recoverable error (nor could a fixed step retry); a NaN the
  // right-hand side does not flag is caught by the check of each step's state.
  const Case cases[] = {{rhs_recoverable, ARK_UNREC_RHSFUNC_ERR, "ARK_UNREC_RHSFUNC_ERR"},
                        {rhs_unrecoverable, ARK_RHSFUNC_FAIL, "ARK_RHSFUNC_FAIL"},
                        {rhs_ok, ARK_POSTPROCESS_STEP_FAIL, "ARK_POSTPROCESS_STEP_FAIL"}};
  for (const auto& c : cases) {
    Recorder rec;
    const auto r = simulate(NanAfterHalf(c.rhs_code), {1.0}, {0.0, 2.0, 0.1}, rk4_options(0.03), &rec);
    CHECK_FALSE(r.completed);
    REQUIRE(r.failure);
    INFO(r.failure->flag_name << ": " << r.failure->message);
    CHECK(r.failure->code == c.expected_code);
    CHECK(r.failure->flag_name == c.expected_name);
    CHECK(!r.failure->message.empty());
    // The last accepted step ends at 0.48: the next one evaluates past 0.5.
    CHECK(r.failure->time == Approx(0.48));
    REQUIRE(r.failure->state.size() == 1);
    CHECK(r.failure->state[0] == Approx(std::exp(-0.48)).epsilon(1e-6));
    CHECK(r.t_final == r.failure->time);
    // Samples up to the failure were delivered, none after it.
    REQUIRE(!rec.times.empty());
    CHECK(rec.times.back() <= r.failure->time);
    CHECK(rec.times.size() == 5);
  }
}

TEST_CASE("RK4 refuses a step that is not positive") {
  CHECK_THROWS_AS(simulate(ExpSine{}, {1.0}, {0.0, 1.0, 0.1}, rk4_options(0.0)), std::invalid_argument);
  CHECK_THROWS_AS(simulate(ExpSine{}, {1.0}, {0.0, 1.0, 0.1}, rk4_options(-0.1)), std::invalid_argument);
}

// ---- erk: ARKODE's adaptive explicit pairs ----

namespace {

SolverOptions erk_options(ExplicitPair pair, double rtol, double atol) {
  SolverOptions o;
  o.method = IntegrationMethod::erk;
  o.explicit_pair = pair;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

const ExplicitPair every_pair[] = {ExplicitPair::bogacki_shampine_3, ExplicitPair::dormand_prince_5,
                                   ExplicitPair::fehlberg_8};

// y' = -y with its integral q' = cos(200 t): the integral varies far faster than the state and
// feeds nothing back, like IAE in the closed loop.
class DecayWithFastIntegral final : public OdeSystem {
 public:
  std::size_t size() const override { return 2; }
  std::size_t quadrature_size() const override { return 1; }
  int rhs(double t, const double* y, double* ydot) const override {
    ydot[0] = -y[0];
    ydot[1] = std::cos(200.0 * t);
    return rhs_ok;
  }
};

}  // namespace

TEST_CASE("every erk pair meets its tolerance on y' = y cos t, and a tighter tolerance costs more and errs less") {
  for (ExplicitPair pair : every_pair) {
    INFO(explicit_pair_name(pair));
    double previous_error = HUGE_VAL, previous_grid_error = HUGE_VAL;
    long previous_evals = 0;
    for (double rtol : {1e-4, 1e-7, 1e-10}) {
      const SolverOptions options = erk_options(pair, rtol, rtol * 1e-2);
      const auto r = simulate(ExpSine{}, {1.0}, {0.0, 10.0, 0.0}, options);
      Recorder rec;
      const auto sampled = simulate(ExpSine{}, {1.0}, {0.0, 10.0, 0.01}, options, &rec);
      REQUIRE(r.completed);
      REQUIRE(sampled.completed);
      const double error = std::abs(r.y_final[0] - std::exp(std::sin(10.0)));
      double grid_error = 0.0;
      for (std::size_t k = 0; k < rec.times.size(); ++k)
        grid_error = std::max(grid_error, std::abs(rec.values[k] - std::exp(std::sin(rec.times[k]))));
      INFO("rtol " << rtol << ": error " << error << " at the end, " << grid_error << " on the grid, "
                   << r.stats.rhs_evals << " evaluations");
      // A local error control keeps the global error within a modest multiple of the tolerance
      // (|y| <= e here).
      CHECK(error < 100.0 * rtol);
      CHECK(error < previous_error);
      CHECK(grid_error < previous_grid_error);
      CHECK(r.stats.rhs_evals > previous_evals);
      // The cubic Hermite interpolant costs no evaluation: samples change neither the steps nor the end.
      CHECK(sampled.stats.rhs_evals == r.stats.rhs_evals);
      CHECK(sampled.y_final[0] == r.y_final[0]);
      previous_error = error;
      previous_grid_error = grid_error;
      previous_evals = r.stats.rhs_evals;
    }
  }
}

TEST_CASE("a higher-order erk pair needs fewer steps at a tight tolerance") {
  long previous_steps = std::numeric_limits<long>::max();
  for (ExplicitPair pair : every_pair) {
    const auto r = simulate(ExpSine{}, {1.0}, {0.0, 10.0, 0.0}, erk_options(pair, 1e-10, 1e-12));
    REQUIRE(r.completed);
    INFO(explicit_pair_name(pair) << ": " << r.stats.steps << " steps");
    CHECK(r.stats.steps < previous_steps);
    previous_steps = r.stats.steps;
  }
}

TEST_CASE("Dormand-Prince reuses its last stage: six evaluations per step attempt, not seven") {
  const auto r = simulate(ExpSine{}, {1.0}, {0.0, 10.0, 0.0}, erk_options(ExplicitPair::dormand_prince_5, 1e-8, 1e-10));
  REQUIRE(r.completed);
  const long attempts = r.stats.steps + r.stats.error_test_failures;
  INFO(r.stats.steps << " steps, " << r.stats.error_test_failures << " rejected, " << r.stats.rhs_evals << " evaluations");
  // Six new stages per attempt and a few for the first step's size estimate and the start.
  CHECK(r.stats.rhs_evals >= 6 * attempts);
  CHECK(r.stats.rhs_evals <= 6 * attempts + 6);
}

TEST_CASE("erk leaves the integrals out of its error test unless quadrature_error_control asks") {
  auto options = erk_options(ExplicitPair::dormand_prince_5, 1e-8, 1e-10);
  const auto free_run = simulate(DecayWithFastIntegral{}, {1.0, 0.0}, {0.0, 5.0, 0.0}, options);
  options.quadrature_error_control = true;
  const auto controlled = simulate(DecayWithFastIntegral{}, {1.0, 0.0}, {0.0, 5.0, 0.0}, options);
  REQUIRE(free_run.completed);
  REQUIRE(controlled.completed);
  INFO(free_run.stats.steps << " steps without, " << controlled.stats.steps << " with the integral in the test");
  // The fast integrand sets the step only when it is in the test.
  CHECK(controlled.stats.steps > 5 * free_run.stats.steps);
  // The state is held to its tolerance either way; the integral only when asked.
  CHECK(free_run.y_final[0] == Approx(std::exp(-5.0)).epsilon(1e-6));
  CHECK(controlled.y_final[0] == Approx(std::exp(-5.0)).epsilon(1e-6));
  const double exact_integral = std::sin(1000.0) / 200.0;
  CHECK(std::abs(controlled.y_final[1] - exact_integral) < 1e-7);
}

TEST_CASE("erk lands exactly on a time event and takes the right-hand side before the switch up to it") {
  const double t_switch = 1.2345678;
  Recorder rec;
  const auto r = simulate(Switched(t_switch), {0.0}, {0.0, 2 * t_switch, 0.01},
                          erk_options(ExplicitPair::dormand_prince_5, 1e-8, 1e-10), &rec);
  REQUIRE(r.completed);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].time == t_switch);
  CHECK(r.stats.restarts == 1);
  // y' is piecewise constant: exact when no step straddles the switch.
  for (std::size_t k = 0; k < rec.times.size(); ++k) {
    const double t = rec.times[k];
    CHECK(rec.values[k] == Approx(t < t_switch ? t : 2 * t_switch - t).margin(1e-12));
  }
  CHECK(r.y_final[0] == Approx(0.0).margin(1e-12));
}

TEST_CASE("erk locates witness crossings in the requested directions to its tolerance") {
  const auto r = simulate(oscillator, {1.0, 0.0}, {0.0, 10.0, 0.0}, erk_options(ExplicitPair::fehlberg_8, 1e-10, 1e-12));
  REQUIRE(r.completed);
  std::vector<EventRecord> y_zero, ydot_zero;
  for (const auto& e : r.events) (e.name == "y_zero" ? y_zero : ydot_zero).push_back(e);
  REQUIRE(y_zero.size() == 2);
  CHECK(y_zero[0].direction == -1);
  CHECK(y_zero[0].time == Approx(pi / 2).margin(1e-8));
  CHECK(y_zero[1].time == Approx(5 * pi / 2).margin(1e-8));
  REQUIRE(ydot_zero.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(ydot_zero[k].direction == (k % 2 == 0 ? 1 : -1));
    CHECK(ydot_zero[k].time == Approx((k + 1) * pi).margin(1e-8));
  }
}

TEST_CASE("an erk run whose right-hand side fails ends as failed with its code, a time it reached and that time's state") {
  struct Case {
    int rhs_code;
    const char* expected_name;
  };
  // A recoverable error is not retried by ERKStep; a NaN that the right-hand side does not flag
  // is taken for an unrecoverable error (an error test would only shrink the step).
  const Case cases[] = {{rhs_recoverable, "ARK_UNREC_RHSFUNC_ERR"},
                        {rhs_unrecoverable, "ARK_RHSFUNC_FAIL"},
                        {rhs_ok, "ARK_RHSFUNC_FAIL"}};
  for (const auto& c : cases) {
    Recorder rec;
    const auto r = simulate(NanAfterHalf(c.rhs_code), {1.0}, {0.0, 2.0, 0.1},
                            erk_options(ExplicitPair::dormand_prince_5, 1e-8, 1e-10), &rec);
    CHECK_FALSE(r.completed);
    REQUIRE(r.failure);
    INFO(r.failure->flag_name << " at " << r.failure->time << ": " << r.failure->message);
    CHECK(r.failure->flag_name == c.expected_name);
    CHECK(!r.failure->message.empty());
    // The last accepted step ends before the right-hand side fails, and the state is that step's.
    CHECK(r.failure->time <= 0.5);
    CHECK(r.failure->time > 0.3);
    REQUIRE(r.failure->state.size() == 1);
    CHECK(r.failure->state[0] == Approx(std::exp(-r.failure->time)).epsilon(1e-6));
    CHECK(r.t_final == r.failure->time);
    REQUIRE(!rec.times.empty());
    CHECK(rec.times.back() <= r.failure->time);
  }
}

TEST_CASE("ARKODE's explicit stepper refuses a CVODE method") {
  const ExpSine system;
  SolverOptions bdf;
  bdf.method = IntegrationMethod::bdf;
  CHECK_THROWS_AS(ArkodeErkSolver(system, 0.0, {1.0}, bdf), std::invalid_argument);
}
