#pragma once
// What the claims of section 4 need at each output sample of a run: the manifold
// coordinates, s and its derivative (eq. 29, evaluated analytically from the plant's actual
// acceleration, not by differences), the lumped disturbance of eq. (7) and the bound's
// growth H of eq. (11). The recorder is a SimulationObserver; the claim evaluators work on
// the recorded trace alone, so they can be fed synthetic traces too.
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/integrators/simulator.hpp"

namespace usv {

class Scenario;

// A LoopSample with every vector zero (Eigen leaves default-constructed vectors unset).
inline LoopSample zeroed_loop_sample() {
  LoopSample s;
  s.eta = s.nu = s.eta_dot = s.nu_dot = Vec3::Zero();
  s.eta_d = s.eta_d_dot = s.eta_d_ddot = s.eta_e = s.omega_e = Vec3::Zero();
  s.tau_commanded = s.tau_applied = s.disturbance = s.sliding = Vec3::Zero();
  return s;
}

struct LyapunovSample {
  double t = 0.0;
  Vec3 eta_e = Vec3::Zero();
  Vec3 X = Vec3::Zero(), Xdot = Vec3::Zero(), Xddot = Vec3::Zero();  // eq. (25)
  Vec3 s = Vec3::Zero(), s_dot = Vec3::Zero();                       // eqs. (25), (29)
  Vec3 Xddot_equivalent = Vec3::Zero();  // the X_ddot of tau_eq (s_dot = 0 without disturbance)
  Vec3 d_l = Vec3::Zero();               // earth-frame lumped disturbance dbar_l of eq. (7)
  Vec3 saturation_deficit = Vec3::Zero();  // R (tau_applied - tau_commanded): the part of dbar_l due to eq. (60)
  Vec3 Minv_d_l = Vec3::Zero();            // Mbar_n^{-1} dbar_l of eq. (35)
  Vec3 switching_accel = Vec3::Zero();     // X_ddot - X_ddot_eq - Mbar_n^{-1} dbar_l: the law's switching part
  double Minv_norm = 0.0;                  // ||M_n^{-1}|| (eq. 32)
  double H = 1.0;                          // eq. (11)
  double V1 = 0.0, dV1 = 0.0;              // eq. (33) and s^T s_dot (eq. 34)
  double l_hat = std::numeric_limits<double>::quiet_NaN();      // adaptive law's state (eq. 43)
  double l_hat_dot = std::numeric_limits<double>::quiet_NaN();
  LoopSample loop = zeroed_loop_sample();  // everything the closed loop saw
};

struct LyapunovTrace {
  std::vector<LyapunovSample> samples;
  std::vector<std::string> controller_signal_names;
  std::vector<std::vector<double>> controller_signals;  // per sample
  // The run's settling times (RunMetrics::convergence_time: the witness crossings, core/settling),
  // filled in by verify_run from the run the trace was recorded on.
  std::array<std::optional<double>, 3> eta_e_convergence;
  std::optional<double> eta_e_convergence_overall;
  bool adaptive() const { return !samples.empty() && !std::isnan(samples.front().l_hat); }
};

// Records a LyapunovSample per output sample, as an observer of the run (RunOptions::observers).
// `manifold` is the controller's (see controllers/manifold_provider.hpp); l_hat is read from the
// controller state named "l_hat" when there is one.
class LyapunovRecorder final : public SimulationObserver {
 public:
  LyapunovRecorder(const Scenario& scenario, const PredefinedTimeManifold& manifold);

  void on_sample(double t, const double* y) override;

  // Moves the trace out (call once, after the run).
  LyapunovTrace take() { return std::move(trace_); }

 private:
  const Scenario& scenario_;
  const PredefinedTimeManifold& manifold_;
  const StateBlock& controller_state_;
  std::optional<std::size_t> l_hat_index_;
  std::vector<double> ydot_, signals_;
  LyapunovTrace trace_;
};

}  // namespace usv
