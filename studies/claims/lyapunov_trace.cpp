#include "usvtrack/studies/claims/lyapunov_trace.hpp"

#include <cmath>

#include "usvtrack/controllers/pt_ntsmc.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace usv {

LyapunovRecorder::LyapunovRecorder(const Scenario& scenario, const PredefinedTimeManifold& manifold)
    : scenario_(scenario), manifold_(manifold),
      controller_state_(scenario.loop().layout().block(loop_state::controller_state)), ydot_(scenario.loop().size()),
      signals_(scenario.controller().signal_names().size()) {
  const auto names = scenario.controller().state_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == "l_hat") l_hat_index_ = i;
  trace_.controller_signal_names = scenario.controller().signal_names();
}

void LyapunovRecorder::on_sample(double t, const double* y) {
  LyapunovSample r;
  LoopSample& s = r.loop;
  const auto& loop = scenario_.loop();
  loop.evaluate(t, y, ydot_.data(), s, signals_.empty() ? nullptr : signals_.data(), nullptr);
  r.t = t;
  r.eta_e = s.eta_e;

  const Mat3 rot = rotation(s.eta[2]);
  // eta_dot = R nu  =>  eta_ddot = R (nu_dot + S(r) nu), since dR/dt = R S(r)
  const Vec3 eta_ddot = rot * (s.nu_dot + skew_yaw(s.nu[2]) * s.nu);
  const ManifoldSample m = manifold_.evaluate(t, s.eta_e, s.omega_e);
  r.X = m.X;
  r.Xdot = m.Xdot;
  r.Xddot = eta_ddot - s.eta_d_ddot - m.gamma.acceleration;  // X = eta_e - Gamma, eq. (25)
  r.s = m.s;
  r.s_dot = manifold_.s_dot(m, r.Xddot);  // eq. (29), corrected factor (PAPER-NOTES note 1)
  r.Xddot_equivalent = m.Xddot_equivalent;
  r.V1 = 0.5 * r.s.squaredNorm();  // eq. (33)
  r.dV1 = r.s.dot(r.s_dot);         // eq. (34)

  // Lumped disturbance of eq. (7). With Mbar = R M R^T and Cbar = R C R^T - Mbar Rdot R^T
  // (eq. 6), Mbar eta_ddot + Cbar eta_dot = R (M nu_dot + M S nu + C nu - M S nu) = R (M nu_dot + C nu):
  // the S(r) terms cancel, for the nominal and for the error matrices alike, so
  //   dbar_l = R (d + (tau_applied - tau_c) - M_u nu_dot - C_u nu - D_u nu),  M_u = M - M_n, ...
  // The commanded tau_c is the input of eq. (7); what the actuator (eq. 60) withholds from it
  // acts on the loop like a disturbance and is part of dbar_l (kept apart in saturation_deficit).
  RigidBodyTerms plant, nominal;
  scenario_.plant().evaluate(t, s.nu, plant);
  scenario_.nominal().evaluate(t, s.nu, nominal);
  const Vec3 deficit = s.tau_applied - s.tau_commanded;
  const Vec3 d_l_body = s.disturbance + deficit - (plant.inertia - nominal.inertia) * s.nu_dot -
                        (plant.coriolis - nominal.coriolis) * s.nu - (plant.damping - nominal.damping) * s.nu;
  r.d_l = rot * d_l_body;
  r.saturation_deficit = rot * deficit;
  r.Minv_d_l = rot * nominal.inertia.partialPivLu().solve(d_l_body);  // Mbar_n^{-1} dbar_l = R M_n^{-1} d_l
  r.switching_accel = r.Xddot - r.Xddot_equivalent - r.Minv_d_l;      // eq. (8) with (30)-(31)
  r.Minv_norm = inverse_inertia_norm(nominal.inertia);
  r.H = disturbance_bound_growth(s.eta_dot);  // eq. (11)

  if (l_hat_index_) {
    r.l_hat = controller_state_.in(y)[*l_hat_index_];
    r.l_hat_dot = controller_state_.in(ydot_.data())[*l_hat_index_];
  }
  trace_.samples.push_back(r);
  trace_.controller_signals.push_back(signals_);
}

}  // namespace usv
