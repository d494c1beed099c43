#include "usvtrack/controllers/adaptive_pt_ntsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace usv {

AdaptivePtNtsmc::AdaptivePtNtsmc(const ControllerSetup& setup, const ManifoldParameters& manifold,
                                 const AdaptationParameters& adaptation, const SwitchingParameters& switching,
                                 const AntiWindupParameters& anti_windup)
    : nominal_(setup.nominal), manifold_(manifold_from_setup(setup, manifold)), adaptation_(adaptation),
      switching_(switching), anti_windup_(anti_windup) {}

void AdaptivePtNtsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const double l_hat = in.state[0];
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const ManifoldSample m = manifold_.evaluate(in.t, eta_e, omega_e);

  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  const Mat3 rot_t = rotation(in.eta[2]).transpose();
  const double H = disturbance_bound_growth(in.eta_dot);        // eq. (11)
  const double inv_norm = inverse_inertia_norm_(n.inertia);
  const double D1_hat = inv_norm * l_hat * H;                    // eq. (42)

  // eq. (43) with ||s^T|| |X_dot|^(alpha-1) read as sum_i |s_i| |X_dot_i|^(alpha-1) (PAPER-NOTES note 4);
  // every term is non-negative, so l_hat never decreases.
  double weighted_s = 0.0;
  for (int i = 0; i < 3; ++i) weighted_s += std::abs(m.s[i]) * m.Xdot_pow_alpha_minus_1[i];
  const double l_hat_rate = adaptation_.varsigma * inv_norm * weighted_s * H;  // eq. (43)

  const Vec3 desired_accel = m.Xddot_equivalent + m.gamma.acceleration + in.ref.acceleration;
  const Vec3 sw = switching(m.s, switching_.kind, switching_.boundary_layer);  // eq. (53) or sign
  const Vec3 tau_eq = equivalent_control(n, in.nu, rot_t, desired_accel);      // eq. (44), first part = (31)
  const Vec3 tau_sw = -n.inertia * (rot_t * (adaptation_.L0 * m.s + (D1_hat + switching_.rho) * sw));  // eq. (44)
  out.tau = tau_eq + tau_sw;
  out.sliding = m.s;
  const double depth = anti_windup_.estimate == EstimateUnderSaturation::freeze
                           ? saturation_depth(anti_windup_, actuator_of(in), out.tau).maxCoeff()
                           : 0.0;
  out.state_derivative[0] = estimate_rate(anti_windup_, l_hat_rate, depth);
  if (out.signals) write_manifold_signals(m, D1_hat, out.signals);
}

std::vector<std::string> AdaptivePtNtsmc::signal_names() const { return manifold_signal_names("D1_hat"); }

std::vector<TimeEvent> AdaptivePtNtsmc::time_events() const {
  return {{"predefined_time", manifold_.parameters().predefined_time}};
}

ParameterReport AdaptivePtNtsmc::parameters() const {
  ParameterReport r = manifold_report(manifold_);
  r.push_back({"l_hat0", {adaptation_.l_hat0}, "", "l_hat(0), initial estimate of l in eq. (42)"});
  r.push_back({"L0", {adaptation_.L0}, "", "L_0 of eq. (44)"});
  r.push_back({"varsigma", {adaptation_.varsigma}, "", "adaptation gain of eq. (43)"});
  for (auto& entry : switching_report(switching_)) r.push_back(std::move(entry));
  for (auto& entry : anti_windup_report(anti_windup_, false, true)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory adaptive_pt_ntsmc_factory() {
  ControllerFactory f;
  f.name = "adaptive-pt-ntsmc";
  f.summary = "adaptive predefined-time NTSMC, eqs. (25)-(27), (41)-(44), (53)";
  f.parameters = manifold_parameter_specs("3");  // section 5.2 uses T = 3 s
  auto l_hat0 = real_param("l_hat0", "0", "l_hat(0): initial estimate of l in eq. (42)");
  // L_0 is not given by the paper; 20 matches PT-NTSMC's l of section 5.1 (the paper asks for
  // a value above the disturbance bound).
  auto L0 = real_param("L0", "20", "L_0 of eq. (44): gain of the linear term L_0 s");
  auto varsigma = real_param("varsigma", "0.5", "varsigma of eq. (43): adaptation gain (0 freezes l_hat)");
  f.parameters.push_back(above(l_hat0, 0.0, false));
  f.parameters.push_back(above(L0, 0.0, false));
  f.parameters.push_back(above(varsigma, 0.0, false));
  for (auto& s : switching_parameter_specs()) f.parameters.push_back(s);
  for (auto& s : anti_windup_parameter_specs(false, true)) {
    // varsigma = 0 holds l_hat at l_hat0: there is no adaptation to freeze.
    if (s.key == "adaptation_when_saturated") also_needs(s, unless("varsigma", {"0"}));
    f.parameters.push_back(s);
  }
  f.create = [](const ControllerSetup& setup, const ParameterView& p) -> std::unique_ptr<Controller> {
    AdaptationParameters a;
    a.l_hat0 = p.real("l_hat0");
    a.L0 = p.real("L0");
    a.varsigma = p.real("varsigma");
    return std::make_unique<AdaptivePtNtsmc>(setup, read_manifold_parameters(p), a, read_switching_parameters(p),
                                             read_anti_windup_parameters(p, false, true));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(adaptive_pt_ntsmc_factory)

}  // namespace usv
