#include "usvtrack/controllers/pt_ntsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"

namespace usv {

void initial_errors(const ControllerSetup& setup, Vec3& e0, Vec3& w0) {
  const ReferenceSample ref = setup.reference.at(setup.t0);
  e0 = setup.eta0 - ref.position;
  w0 = rotation(setup.eta0[2]) * setup.nu0 - ref.velocity;
}

double disturbance_bound_growth(const Vec3& eta_dot) {
  const double speed = eta_dot.norm();
  return 1.0 + speed + speed * speed;  // eq. (11)
}

Vec3 equivalent_control(const RigidBodyTerms& nominal, const Vec3& nu, const Mat3& rot_t, const Vec3& desired_accel) {
  // eq. (31): R^T Mbar_n a + R^T (Cbar_n + Dbar_n) eta_dot, with the earth-frame matrices of
  // eq. (6) written in the body frame (R^T Cbar_n eta_dot = C_n nu - M_n S(r) nu).
  return nominal.inertia * (rot_t * desired_accel - skew_yaw(nu[2]) * nu) + nominal.coriolis * nu +
         nominal.damping * nu;
}

PredefinedTimeManifold manifold_from_setup(const ControllerSetup& setup, const ManifoldParameters& params) {
  Vec3 e0, w0;
  initial_errors(setup, e0, w0);
  return PredefinedTimeManifold(params, e0, w0);
}

PtNtsmc::PtNtsmc(const ControllerSetup& setup, const PtNtsmcParameters& parameters)
    : nominal_(setup.nominal), p_(parameters), manifold_(manifold_from_setup(setup, parameters.manifold)) {}

void PtNtsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const ManifoldSample m = manifold_.evaluate(in.t, eta_e, omega_e);

  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  const Mat3 rot_t = rotation(in.eta[2]).transpose();
  const double H = disturbance_bound_growth(in.eta_dot);                  // eq. (11)
  const double D1 = inverse_inertia_norm_(n.inertia) * p_.disturbance_bound_l * H;  // eq. (32)
  const Vec3 desired_accel = m.Xddot_equivalent + m.gamma.acceleration + in.ref.acceleration;  // eq. (31)
  const Vec3 sw = switching(m.s, p_.switching.kind, p_.switching.boundary_layer);  // eq. (53) or sign

  const Vec3 tau_eq = equivalent_control(n, in.nu, rot_t, desired_accel);  // eq. (31)
  const Vec3 tau_sw = -n.inertia * (rot_t * ((D1 + p_.switching.rho) * sw));  // eq. (32)
  out.tau = tau_eq + tau_sw;                                               // eq. (30)
  out.sliding = m.s;
  if (out.signals) write_manifold_signals(m, D1, out.signals);
}

std::vector<std::string> PtNtsmc::signal_names() const { return manifold_signal_names("D1"); }

std::vector<std::string> manifold_signal_names(const std::string& gain_name) {
  return {"X_x", "X_y", "X_psi", "Xdot_x", "Xdot_y", "Xdot_psi", "Gamma_x", "Gamma_y", "Gamma_psi", gain_name};
}

void write_manifold_signals(const ManifoldSample& m, double switching_gain, double* signals) {
  for (int i = 0; i < 3; ++i) {
    signals[i] = m.X[i];
    signals[3 + i] = m.Xdot[i];
    signals[6 + i] = m.gamma.value[i];
  }
  signals[9] = switching_gain;
}

// T is the law's settling bound (Theorem 1): the after-T metrics and the claims' T take it.
std::vector<TimeEvent> PtNtsmc::time_events() const {
  return {{"predefined_time", manifold_.parameters().predefined_time, EventRole::settling_bound}};
}

ParameterReport manifold_derived_report(const PredefinedTimeManifold& manifold) {
  const auto& s = manifold.solution();
  auto vec = [](const Vec3& v) { return std::vector<double>{v[0], v[1], v[2]}; };
  return {
      {"gamma", {manifold.parameters().gamma()}, "", "(alpha - 1) / alpha"},
      {"a", vec(s.a), "", "solved from eq. (41)"},
      {"chi", vec(s.chi), "", "solved from eq. (41); errors taken as eta - eta_d"},
      {"X0", vec(s.X0), "", "X(0)"},
      {"Xdot0", vec(s.Xdot0), "", "X_dot(0)"},
      {"predicted_T0", vec(s.predicted_T0), "", "Theorem 2's T_0 for the solved a"},
  };
}

ParameterReport PtNtsmc::parameters() const {
  ParameterReport r = parameter_report(p_);
  for (auto& entry : manifold_derived_report(manifold_)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory pt_ntsmc_factory() {
  return controller_factory<PtNtsmcParameters>(
      "pt-ntsmc", "predefined-time NTSMC, eqs. (25)-(32), (41), (53)",
      [](const ControllerSetup& setup, const PtNtsmcParameters& p) { return std::make_unique<PtNtsmc>(setup, p); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(pt_ntsmc_factory)

}  // namespace usv
