#pragma once
// Small ODE systems with known solutions and an observer that records them, shared by the tests
// of simulate() under CVODE and under RK4 (tests/integrators/*_test.cpp).
#include <cstddef>
#include <utility>
#include <vector>

#include "usvtrack/core/ode_system.hpp"
#include "usvtrack/integrators/simulator.hpp"

namespace usv::test_systems {

// y'' = -y from y = 1, y' = 0: y = cos t, y' = -sin t. Witness i, if given, is state i: y (zeros at
// pi/2 + k pi), then y' (zeros at k pi).
class Oscillator final : public OdeSystem {
 public:
  explicit Oscillator(std::vector<WitnessSpec> witnesses = {}) : witnesses_(std::move(witnesses)) {}
  std::size_t size() const override { return 2; }
  int rhs(double, const double* y, double* ydot) const override {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    return rhs_ok;
  }
  const std::vector<WitnessSpec>& witnesses() const override { return witnesses_; }
  void witness_values(double, const double* y, double* g) const override {
    for (std::size_t i = 0; i < witnesses_.size(); ++i) g[i] = y[i];
  }

 private:
  std::vector<WitnessSpec> witnesses_;
};

// y' = +1 before the switch time and -1 from it on: y(T) = T, y(2T) = 0 exactly.
class Switched final : public OdeSystem {
 public:
  explicit Switched(double t_switch) : t_switch_(t_switch) {}
  std::size_t size() const override { return 1; }
  int rhs(double t, const double*, double* ydot) const override {
    ydot[0] = t < t_switch_ ? 1.0 : -1.0;
    return rhs_ok;
  }
  std::vector<TimeEvent> time_events() const override { return {{"switch", t_switch_}}; }

 private:
  double t_switch_;
};

// Two time events at one time (y' = 1 throughout): both are reported, nothing is integrated between.
class TwoEventsAtOnce final : public OdeSystem {
 public:
  std::size_t size() const override { return 1; }
  int rhs(double, const double*, double* ydot) const override {
    ydot[0] = 1.0;
    return rhs_ok;
  }
  std::vector<TimeEvent> time_events() const override { return {{"first", 0.5}, {"second", 0.5}}; }
};

// The first component at every output sample and at every event.
class Recorder final : public SimulationObserver {
 public:
  void on_sample(double t, const double* y) override {
    times.push_back(t);
    values.push_back(y[0]);
  }
  void on_event(const EventRecord& e, const double* y) override {
    event_times.push_back(e.time);
    event_values.push_back(y[0]);
  }
  std::vector<double> times, values, event_times, event_values;
};

}  // namespace usv::test_systems
