#include "usvtrack/integrators/rk4_integrator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

#include "usvtrack/core/parameters.hpp"  // format_real

namespace usv {

namespace {

const char* rk4_flag_name(int code) {
  switch (code) {
    case rk4_rhs_fail: return "RK4_RHS_FAIL";
    case rk4_rhs_recoverable_fail: return "RK4_RHS_RECOVERABLE_FAIL";
    case rk4_nonfinite_state: return "RK4_NONFINITE_STATE";
    case rk4_witness_fail: return "RK4_WITNESS_FAIL";
    default: return "RK4_UNKNOWN";
  }
}

int sign_of(double v) { return v > 0.0 ? 1 : v < 0.0 ? -1 : 0; }

bool wanted(Crossing c, int direction) {
  return c == Crossing::either || (c == Crossing::rising && direction > 0) || (c == Crossing::falling && direction < 0);
}

struct Crossed {
  std::size_t witness;
  double time;
  int direction;
};

// One integration: the buffers, the last step (for interpolation) and the counters.
class Rk4Run {
 public:
  Rk4Run(const OdeSystem& system, const SimulationSpan& span, SimulationObserver* observer)
      : system_(system), span_(span), observer_(observer), n_(system.size()),
        witness_count_(system.witnesses().size()), y_(n_), y_next_(n_), f_(n_), f_next_(n_), stage_(n_), k2_(n_),
        k3_(n_), k4_(n_), interpolated_(n_), g_(witness_count_), g_end_(witness_count_), g_probe_(witness_count_),
        last_sign_(witness_count_, 0) {}

  SimulationResult run(const std::vector<double>& y0, double step) {
    y_ = y0;
    double t = span_.t0;
    std::vector<TimeEvent> pending;
    for (const auto& e : system_.time_events())
      if (e.time > span_.t0 && e.time < span_.t_final) pending.push_back(e);
    std::sort(pending.begin(), pending.end(), [](const auto& a, const auto& b) { return a.time < b.time; });

    if (observer_) observer_->on_sample(t, y_.data());
    sample_index_ = 1;
    next_sample_ = sample_time(sample_index_);
    if (evaluate_rhs(t, y_.data(), f_.data(), t, y_.data()) && evaluate_witnesses(t, y_.data(), g_.data(), t)) {
      for (std::size_t i = 0; i < witness_count_; ++i) last_sign_[i] = sign_of(g_[i]);
      for (std::size_t e = 0; e <= pending.size() && !result_.failure && !result_.interrupted; ++e) {
        const bool at_event = e < pending.size();
        const double stop = at_event ? pending[e].time : span_.t_final;
        if (!integrate_segment(t, stop, step, at_event)) break;
        if (!at_event) break;
        EventRecord ev{pending[e].name, t, 0};
        result_.events.push_back(ev);
        if (observer_) observer_->on_event(ev, y_.data());
        ++result_.stats.restarts;
        // The right-hand side switches here (Gamma of eq. 27 ends at T): the slope that starts
        // the next segment is taken at the event time itself.
        if (!evaluate_rhs(t, y_.data(), f_.data(), t, y_.data())) break;
      }
    }
    result_.completed = !result_.failure && !result_.interrupted;
    result_.t_final = t;
    result_.y_final = y_;
    return std::move(result_);
  }

 private:
  // Output time k, as integrators/simulator.cpp defines it.
  double sample_time(long k) const {
    if (span_.output_interval <= 0.0) return k == 0 ? span_.t0 : span_.t_final;
    return std::min(span_.t0 + static_cast<double>(k) * span_.output_interval, span_.t_final);
  }

  // Steps from t to stop on the grid t + k h; the one step that would cross stop ends on it.
  // A remainder below 1e-6 h is absorbed into the last full step instead of making a sliver.
  bool integrate_segment(double& t, double stop, double step, bool at_event) {
    const double t_start = t;
    if (stop <= t_start) return true;  // two time events at one time: nothing between them
    const double ratio = (stop - t_start) / step;
    const long count = std::max(1L, static_cast<long>(std::ceil(ratio - 1e-6)));
    for (long k = 1; k <= count; ++k) {
      const double t_next = k == count ? stop : t_start + static_cast<double>(k) * step;
      // A step that ends on a time event evaluates its end (k4 and the end slope of the
      // interpolant) just before the event, in the right-hand side that holds before the switch,
      // as CVODE does with its stop time.
      const double t_end_eval = k == count && at_event ? std::nextafter(stop, t_start) : t_next;
      if (observer_ && observer_->stop_requested()) {
        result_.interrupted = true;
        return false;
      }
      if (!take_step(t, t_next, t_end_eval)) return false;
      if (!report_step(t, t_next)) return false;
      t = t_next;
      std::swap(y_, y_next_);
      std::swap(f_, f_next_);
      std::swap(g_, g_end_);
      if (sample_index_ < 0) return true;  // the last sample (t_final) is out
    }
    return true;
  }

  // y_next_ = RK4 step from (t, y_) to t_next, f_next_ = f(t_end_eval, y_next_).
  bool take_step(double t, double t_next, double t_end_eval) {
    const double h = t_next - t;
    const double half = 0.5 * h;
    const double* y = y_.data();
    const double* k1 = f_.data();
    for (std::size_t i = 0; i < n_; ++i) stage_[i] = y[i] + half * k1[i];
    if (!evaluate_rhs(t + half, stage_.data(), k2_.data(), t, y)) return false;
    for (std::size_t i = 0; i < n_; ++i) stage_[i] = y[i] + half * k2_[i];
    if (!evaluate_rhs(t + half, stage_.data(), k3_.data(), t, y)) return false;
    for (std::size_t i = 0; i < n_; ++i) stage_[i] = y[i] + h * k3_[i];
    if (!evaluate_rhs(t_end_eval, stage_.data(), k4_.data(), t, y)) return false;
    bool finite = true;
    for (std::size_t i = 0; i < n_; ++i) {
      y_next_[i] = y[i] + (h / 6.0) * (k1[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
      finite = finite && std::isfinite(y_next_[i]);
    }
    if (!finite) {
      fail(rk4_nonfinite_state, "the RK4 step from t = " + format_real(t) + " with h = " + format_real(h) +
                                    " produced a non-finite state (try a smaller solver.step)",
           t, y);
      return false;
    }
    if (!evaluate_rhs(t_end_eval, y_next_.data(), f_next_.data(), t, y)) return false;
    ++result_.stats.steps;
    result_.stats.last_step = h;
    step_t0_ = t;
    step_h_ = h;
    return true;
  }

  // Cubic Hermite interpolant of the last step through (y_, f_) and (y_next_, f_next_): fourth
  // order accurate like the step itself.
  void interpolate(double t, double* out) const {
    const double s = (t - step_t0_) / step_h_;
    const double r = 1.0 - s;
    const double h00 = (1.0 + 2.0 * s) * r * r;
    const double h10 = s * r * r * step_h_;
    const double h01 = s * s * (3.0 - 2.0 * s);
    const double h11 = -s * s * r * step_h_;
    for (std::size_t i = 0; i < n_; ++i) out[i] = h00 * y_[i] + h10 * f_[i] + h01 * y_next_[i] + h11 * f_next_[i];
  }

  // Witness crossings within the step, then samples and events in time order.
  bool report_step(double t, double t_next) {
    crossed_.clear();
    if (witness_count_ > 0) {
      if (!evaluate_witnesses(t_next, y_next_.data(), g_end_.data(), t)) return false;
      for (std::size_t i = 0; i < witness_count_; ++i) {
        const int s = sign_of(g_end_[i]);
        if (s == 0) continue;  // decided when the witness leaves zero
        if (last_sign_[i] != 0 && s != last_sign_[i]) {
          double root = t_next;
          if (!locate_root(i, t, g_[i], t_next, g_end_[i], root)) return false;
          if (wanted(system_.witnesses()[i].direction, s)) crossed_.push_back({i, root, s});
        }
        last_sign_[i] = s;
      }
      std::stable_sort(crossed_.begin(), crossed_.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
    }
    for (const auto& c : crossed_) {
      emit_samples_until(c.time, t_next, false);
      EventRecord ev{system_.witnesses()[c.witness].name, c.time, c.direction};
      result_.events.push_back(ev);
      if (observer_) {
        interpolate(c.time, interpolated_.data());
        observer_->on_event(ev, interpolated_.data());
      }
    }
    emit_samples_until(t_next, t_next, true);
    return true;
  }

  // Samples at output times up to limit (inclusive when inclusive is set) within the last step.
  void emit_samples_until(double limit, double t_next, bool inclusive) {
    while (sample_index_ >= 0 && (inclusive ? next_sample_ <= limit : next_sample_ < limit)) {
      if (observer_) {
        if (next_sample_ >= t_next) {
          observer_->on_sample(next_sample_, y_next_.data());
        } else {
          interpolate(next_sample_, interpolated_.data());
          observer_->on_sample(next_sample_, interpolated_.data());
        }
      }
      if (next_sample_ >= span_.t_final) {
        sample_index_ = -1;
        return;
      }
      ++sample_index_;
      next_sample_ = sample_time(sample_index_);
    }
  }

  // Illinois (modified regula falsi) on witness i along the interpolant, between a with g_a and
  // b with g_b of opposite signs (or g_a = 0), to CVODE's time tolerance 100 u max(|t|, |h|).
  // The root is the end of the final bracket on the far side of the crossing, as CVODE reports.
  bool locate_root(std::size_t i, double a, double g_a, double b, double g_b, double& root) {
    if (g_a == 0.0) {
      root = a;
      return true;
    }
    const double tol = 100.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(b), std::abs(b - a));
    int side = 0;
    for (int it = 0; it < 200 && b - a > tol; ++it) {
      double m = b - g_b * (b - a) / (g_b - g_a);
      // Keep the probe strictly inside the bracket so the bracket always shrinks.
      const double margin = 0.5 * tol;
      if (!(m > a + margin && m < b - margin)) m = 0.5 * (a + b);
      interpolate(m, interpolated_.data());
      if (!evaluate_witnesses(m, interpolated_.data(), g_probe_.data(), step_t0_)) return false;
      const double g_m = g_probe_[i];
      if (g_m == 0.0) {
        b = m;
        break;
      }
      if (sign_of(g_m) == sign_of(g_b)) {
        b = m;
        g_b = g_m;
        if (side == 1) g_a *= 0.5;  // the Illinois step: halve the stale end
        side = 1;
      } else {
        a = m;
        g_a = g_m;
        if (side == -1) g_b *= 0.5;
        side = -1;
      }
    }
    root = b;
    return true;
  }

  // f(t, y) into out; on failure records it at (t_fail, y_fail), the last accepted state.
  bool evaluate_rhs(double t, const double* y, double* out, double t_fail, const double* y_fail) {
    int flag = rhs_unrecoverable;
    std::string message;
    ++result_.stats.rhs_evals;
    try {
      flag = system_.rhs(t, y, out);
    } catch (const std::exception& e) {
      message = std::string("exception in the right-hand side: ") + e.what();
    }
    if (flag == rhs_ok) return true;
    if (flag > 0) {
      fail(rk4_rhs_recoverable_fail,
           "the right-hand side reported a recoverable error at t = " + format_real(t) +
               "; a fixed-step method has no smaller step to retry with (try a smaller solver.step)",
           t_fail, y_fail);
    } else {
      if (message.empty()) message = "the right-hand side reported an unrecoverable error at t = " + format_real(t);
      fail(rk4_rhs_fail, message, t_fail, y_fail);
    }
    return false;
  }

  bool evaluate_witnesses(double t, const double* y, double* g, double t_fail) {
    ++result_.stats.root_function_evals;
    try {
      system_.witness_values(t, y, g);
      return true;
    } catch (const std::exception& e) {
      fail(rk4_witness_fail, std::string("exception in a witness function: ") + e.what(), t_fail, y_.data());
      return false;
    }
  }

  void fail(int code, const std::string& message, double t, const double* y) {
    SimulationFailure f;
    f.code = code;
    f.flag_name = rk4_flag_name(code);
    f.message = message;
    f.time = t;
    f.state.assign(y, y + n_);
    result_.failure = std::move(f);
  }

  const OdeSystem& system_;
  const SimulationSpan& span_;
  SimulationObserver* observer_;
  std::size_t n_, witness_count_;
  std::vector<double> y_, y_next_, f_, f_next_, stage_, k2_, k3_, k4_, interpolated_;
  std::vector<double> g_, g_end_, g_probe_;
  std::vector<int> last_sign_;  // the sign of each witness when it was last non-zero
  std::vector<Crossed> crossed_;
  long sample_index_ = 0;  // -1 once the sample at t_final is out
  double next_sample_ = 0.0;
  double step_t0_ = 0.0, step_h_ = 1.0;
  SimulationResult result_;
};

}  // namespace

SimulationResult simulate_rk4(const OdeSystem& system, const std::vector<double>& y0, const SimulationSpan& span,
                              const SolverOptions& options, SimulationObserver* observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!(options.fixed_step > 0.0) || !std::isfinite(options.fixed_step))
    throw std::invalid_argument("the RK4 step must be positive and finite, got " + format_real(options.fixed_step));
  if (y0.size() != system.size()) throw std::invalid_argument("initial state has the wrong size");
  if (!(span.t_final > span.t0)) throw std::invalid_argument("the span must end after it starts");
  Rk4Run run(system, span, observer);
  SimulationResult result = run.run(y0, options.fixed_step);
  result.stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace usv
