#include "usvtrack/integrators/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <time.h>

#include "usvtrack/integrators/arkode_erk_solver.hpp"
#include "usvtrack/integrators/cvode_solver.hpp"
#include "usvtrack/integrators/stepper.hpp"

namespace usv {

namespace {

bool runs_on_cvode(IntegrationMethod method) {
  return method == IntegrationMethod::bdf || method == IntegrationMethod::adams;
}

// CVODE for bdf and adams, ARKODE's explicit Runge-Kutta for rk4 and erk: the loop below is the same.
std::unique_ptr<Stepper> make_stepper(const OdeSystem& system, const std::vector<double>& y0,
                                      const SimulationSpan& span, const SolverOptions& options) {
  if (runs_on_cvode(options.method)) return std::make_unique<CvodeSolver>(system, span.t0, y0, options);
  if (!(span.t_final > span.t0)) throw std::invalid_argument("the span must end after it starts");
  return std::make_unique<ArkodeErkSolver>(system, span.t0, y0, options);
}

// The CPU time of the calling thread: what a run costs when other runs share the machine.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// How close to t a time must be to be taken as t: CVODE and ARKODE refuse a tout or a stop time
// that close (CV_TOO_CLOSE, ARK_TOO_CLOSE).
double within_rounding(double t) { return 64.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t)); }

// Hands every sample and event to each observer in turn.
class ObserverList {
 public:
  explicit ObserverList(const SimulationObservers& observers) : observers_(observers) {
    for (std::size_t i = 0; i < observers_.size(); ++i)
      if (!observers_[i]) throw std::invalid_argument("simulate: observer " + std::to_string(i) + " is null");
  }
  void sample(double t, const double* y) const {
    for (SimulationObserver* o : observers_) o->on_sample(t, y);
  }
  void event(const EventRecord& e, const double* y) const {
    for (SimulationObserver* o : observers_) o->on_event(e, y);
  }
  bool stop_requested() const {
    return std::any_of(observers_.begin(), observers_.end(), [](const SimulationObserver* o) { return o->stop_requested(); });
  }

 private:
  const SimulationObservers& observers_;
};

}  // namespace

SimulationResult simulate(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                          const SolverOptions& options, SimulationObserver* observer) {
  return simulate(system, y0, span, options, observer ? SimulationObservers{observer} : SimulationObservers{});
}

SimulationResult simulate(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                          const SolverOptions& options, const SimulationObservers& observer_list) {
  const ObserverList observers(observer_list);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  SimulationResult result;
  const std::unique_ptr<Stepper> stepper = make_stepper(system, y0, span, options);
  Stepper& solver = *stepper;

  // The one-time events, then the occurrences of the periodic ones (a controller's samples): at
  // equal times in that order, each periodic event's in its declared order (a stable sort).
  struct Pending {
    TimeEvent event;
    bool periodic = false;
  };
  std::vector<Pending> pending;
  for (const auto& e : system.time_events())
    if (e.time > span.t0 && e.time < span.t_final) pending.push_back({e, false});
  for (const auto& p : system.periodic_events()) {
    if (!(p.period > 0.0)) throw std::invalid_argument("periodic event '" + p.name + "' has no positive period");
    for (long k = 0;; ++k) {
      // Each occurrence from t0 by one product, so that the k-th falls at t0 + phase + k h to rounding,
      // with no sum of rounding errors over the run.
      const double time = span.t0 + p.phase + static_cast<double>(k) * p.period;
      if (time >= span.t_final) break;
      if (time > span.t0) pending.push_back({{p.name, time}, true});
    }
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [](const auto& a, const auto& b) { return a.event.time < b.event.time; });
  std::size_t next_event = 0;
  std::vector<double> changed_state(solver.size());

  const auto& witnesses = system.witnesses();
  double t = span.t0;
  long sample_index = 0;
  auto sample_time = [&](long k) {
    if (span.output_interval <= 0.0) return k == 0 ? span.t0 : span.t_final;
    return std::min(span.t0 + static_cast<double>(k) * span.output_interval, span.t_final);
  };
  observers.sample(t, solver.y());
  ++sample_index;
  double next_sample = sample_time(sample_index);
  double stop = next_event < pending.size() ? pending[next_event].event.time : span.t_final;
  solver.set_stop_time(stop);

  bool first_step = true;
  std::vector<double> interpolated(solver.size());
  while (true) {
    if (observers.stop_requested()) {
      result.interrupted = true;
      break;
    }
    const double tout = std::min(next_sample, stop);
    // A sample that falls within rounding of where the solver stands (a grid time next to an event
    // time, 1.4 against 140 * 0.01) is taken here: CVODE and ARKODE refuse a tout that close
    // (CV_TOO_CLOSE, ARK_TOO_CLOSE).
    if (next_sample <= stop && next_sample - t <= within_rounding(t)) {
      observers.sample(next_sample, solver.y());
      if (next_sample >= span.t_final) break;
      ++sample_index;
      next_sample = sample_time(sample_index);
      continue;
    }
    int flag;
    if (first_step) {
      // One internal step towards the stop time: CVODE bounds its initial step by the distance
      // to tout, and that distance must not be the output interval (a fixed step is the same either way).
      first_step = false;
      flag = solver.step_once(stop, t);
      if (flag >= 0) {
        while (next_sample < t && next_sample < stop) {
          solver.interpolate(next_sample, interpolated.data());
          observers.sample(next_sample, interpolated.data());
          ++sample_index;
          next_sample = sample_time(sample_index);
        }
        if (flag == step_success && t < std::min(next_sample, stop)) continue;
        if (flag == step_success) flag = solver.advance(std::min(next_sample, stop), t);
      }
    } else {
      flag = solver.advance(tout, t);
    }
    if (flag == step_root) {
      const auto info = solver.root_info();
      for (std::size_t i = 0; i < info.size(); ++i) {
        if (info[i] == 0) continue;
        EventRecord ev{witnesses[i].name, t, info[i]};
        result.events.push_back(ev);
        observers.event(ev, solver.y());
      }
      continue;
    }
    if (flag < 0) {
      SimulationFailure f;
      f.integrator = runs_on_cvode(options.method) ? "CVODE" : "ARKODE";
      f.code = flag;
      f.flag_name = solver.return_flag_name(flag);
      f.message = solver.last_message();
      f.time = t;
      f.state.assign(solver.y(), solver.y() + solver.size());
      result.failure = std::move(f);
      break;
    }
    // step_success at tout, or step_stop_time at the stop time. An output sample within rounding after
    // an event's time is taken here, before the event, as one at its time exactly is: a row at a sample
    // of a sampled law shows the value held up to it, whatever the rounding of the two grids.
    const bool at_event = t >= stop && next_sample > t && next_sample - t <= within_rounding(t);
    if (t >= next_sample || at_event) {
      observers.sample(at_event ? next_sample : t, solver.y());
      if (next_sample >= span.t_final) break;
      ++sample_index;
      next_sample = sample_time(sample_index);
    }
    if (t >= stop) {
      if (stop >= span.t_final) break;
      // Time events at one time are all taken here, with nothing integrated between them (a stop
      // time where the integrator stands is refused).
      // The system may change its discrete entries at each (a sample of a sampled-data controller);
      // the solver restarts from the state they leave.
      bool changed = false;
      std::copy(solver.y(), solver.y() + solver.size(), changed_state.begin());
      std::optional<std::string> event_fault;
      do {
        EventRecord ev{pending[next_event].event.name, t, 0};
        if (!pending[next_event].periodic) result.events.push_back(ev);
        observers.event(ev, changed_state.data());
        try {
          changed = system.apply_event(ev, changed_state.data()) || changed;
        } catch (const std::exception& e) {  // a law's fault at its sample fails the run as in the right-hand side
          event_fault = "exception at the event " + ev.name + ": " + e.what();
          break;
        }
        // Each event restarts the solver (Gamma of eq. 27 ends at T; a new sample is held), from the
        // state the events so far left.
        if (changed) solver.reinit(t, changed_state.data());
        else solver.reinit(t);
        ++next_event;
        // An event within rounding of t (a sample at 100 * 0.01 beside T = 1) is taken here too: a
        // stop time that close is refused by the integrators.
      } while (next_event < pending.size() && pending[next_event].event.time <= t + within_rounding(t));
      if (event_fault) {
        SimulationFailure f;
        f.integrator = runs_on_cvode(options.method) ? "CVODE" : "ARKODE";
        f.code = rhs_unrecoverable;
        f.flag_name = "EVENT_FAILURE";
        f.message = *event_fault;
        f.time = t;
        f.state.assign(solver.y(), solver.y() + solver.size());
        result.failure = std::move(f);
        break;
      }
      stop = next_event < pending.size() ? pending[next_event].event.time : span.t_final;
      solver.set_stop_time(stop);
    }
  }
  result.completed = !result.failure && !result.interrupted;
  result.t_final = t;
  result.y_final.assign(solver.y(), solver.y() + solver.size());
  result.stats = solver.stats();
  result.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.stats.cpu_s = thread_cpu_seconds() - cpu_start;
  return result;
}

}  // namespace usv
