#include "usvtrack/controllers/pt_ntsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"

namespace usv {

std::vector<ParameterSpec> manifold_parameter_specs(const std::string& default_T) {
  auto T = real_param("predefined_time", default_T, "T of eq. (27): Gamma(t) vanishes from T on", "s");
  auto Tc = real_param("settling_time", "", "T_c of eq. (41); empty means T_c = T, as in section 5", "s");
  Tc.optional = true;
  auto alpha = real_param("alpha", "27/19", "alpha of eq. (25)");
  auto b = real_param("b", "0.005", "b of eq. (25): rate of the variable gain");
  auto kappa = real_param("kappa", "0.008", "kappa of eq. (27)");
  auto delta = real_param("delta", "4.1", "delta of eq. (27)");
  return {above(T, 0.0), above(Tc, 0.0), below(above(alpha, 1.0), 2.0), above(b, 0.0), above(kappa, 0.0),
          above(delta, 4.0)};
}

ManifoldParameters read_manifold_parameters(const ParameterView& p) {
  ManifoldParameters m;
  m.predefined_time = p.real("predefined_time");
  m.settling_time = p.optional_real("settling_time").value_or(m.predefined_time);
  if (m.settling_time < m.predefined_time)
    throw ConfigError("key '" + p.prefix() + "settling_time' = " + format_real(m.settling_time) +
                      " is below predefined_time = " + format_real(m.predefined_time) +
                      "; allowed: settling_time >= predefined_time (Theorem 2: T_c = max(T_0, T))");
  m.alpha = p.real("alpha");
  m.b = p.real("b");
  m.kappa = p.real("kappa");
  m.delta = p.real("delta");
  return m;
}

std::vector<ParameterSpec> switching_parameter_specs() {
  auto rho = real_param("rho", "0.01", "rho of eq. (32): margin over the disturbance bound");
  auto h = real_param("boundary_layer", "0.01", "h of the sat function, eq. (53)");
  auto kind = choice_param("switching", "sat", {"sat", "sign"}, "switching function: sat of eq. (53) or sign");
  return {above(rho, 0.0), used_when(above(h, 0.0), "switching", {"sat"}), kind};
}

SwitchingParameters read_switching_parameters(const ParameterView& p) {
  SwitchingParameters s;
  s.rho = p.real("rho");
  s.boundary_layer = p.real("boundary_layer");
  s.kind = p.text("switching") == "sign" ? Switching::sign : Switching::sat;
  return s;
}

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

ParameterReport switching_report(const SwitchingParameters& s) {
  return {{"rho", {s.rho}, "", ""},
          {"boundary_layer", {s.boundary_layer}, "", "h of eq. (53)"},
          {"switching", {}, s.kind == Switching::sat ? "sat" : "sign", ""}};
}

PtNtsmc::PtNtsmc(const ControllerSetup& setup, const ManifoldParameters& manifold, double disturbance_bound_l,
                 const SwitchingParameters& switching)
    : nominal_(setup.nominal), manifold_(manifold_from_setup(setup, manifold)), l_(disturbance_bound_l),
      switching_(switching) {}

void PtNtsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const ManifoldSample m = manifold_.evaluate(in.t, eta_e, omega_e);

  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  const Mat3 rot_t = rotation(in.eta[2]).transpose();
  const double H = disturbance_bound_growth(in.eta_dot);                  // eq. (11)
  const double D1 = inverse_inertia_norm_(n.inertia) * l_ * H;            // eq. (32)
  const Vec3 desired_accel = m.Xddot_equivalent + m.gamma.acceleration + in.ref.acceleration;  // eq. (31)
  const Vec3 sw = switching(m.s, switching_.kind, switching_.boundary_layer);  // eq. (53) or sign

  const Vec3 tau_eq = equivalent_control(n, in.nu, rot_t, desired_accel);  // eq. (31)
  const Vec3 tau_sw = -n.inertia * (rot_t * ((D1 + switching_.rho) * sw));  // eq. (32)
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

std::vector<TimeEvent> PtNtsmc::time_events() const { return {{"predefined_time", manifold_.parameters().predefined_time}}; }

ParameterReport manifold_report(const PredefinedTimeManifold& manifold) {
  const auto& p = manifold.parameters();
  const auto& s = manifold.solution();
  auto vec = [](const Vec3& v) { return std::vector<double>{v[0], v[1], v[2]}; };
  return {
      {"predefined_time", {p.predefined_time}, "", "T"},
      {"settling_time", {p.settling_time}, "", "T_c"},
      {"alpha", {p.alpha}, "", ""},
      {"gamma", {p.gamma()}, "", "(alpha - 1) / alpha"},
      {"b", {p.b}, "", ""},
      {"kappa", {p.kappa}, "", ""},
      {"delta", {p.delta}, "", ""},
      {"a", vec(s.a), "", "solved from eq. (41)"},
      {"chi", vec(s.chi), "", "solved from eq. (41); errors taken as eta - eta_d"},
      {"X0", vec(s.X0), "", "X(0)"},
      {"Xdot0", vec(s.Xdot0), "", "X_dot(0)"},
      {"predicted_T0", vec(s.predicted_T0), "", "Theorem 2's T_0 for the solved a"},
  };
}

ParameterReport PtNtsmc::parameters() const {
  ParameterReport r = manifold_report(manifold_);
  r.push_back({"disturbance_bound_l", {l_}, "", "l of eq. (11), D_l = l H"});
  for (auto& entry : switching_report(switching_)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory pt_ntsmc_factory() {
  ControllerFactory f;
  f.name = "pt-ntsmc";
  f.summary = "predefined-time NTSMC, eqs. (25)-(32), (41), (53)";
  f.parameters = manifold_parameter_specs("1");
  auto l = real_param("disturbance_bound_l", "20", "l of eq. (11): D_l = l H bounds the lumped disturbance");
  f.parameters.push_back(above(l, 0.0, false));
  for (auto& s : switching_parameter_specs()) f.parameters.push_back(s);
  f.create = [](const ControllerSetup& setup, const ParameterView& p) -> std::unique_ptr<Controller> {
    return std::make_unique<PtNtsmc>(setup, read_manifold_parameters(p), p.real("disturbance_bound_l"),
                                     read_switching_parameters(p));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(pt_ntsmc_factory)

}  // namespace usv
