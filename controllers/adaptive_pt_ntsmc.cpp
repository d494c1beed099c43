#include "usvtrack/controllers/adaptive_pt_ntsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace usv {

AdaptivePtNtsmc::AdaptivePtNtsmc(const ControllerSetup& setup, const AdaptivePtNtsmcParameters& parameters)
    : nominal_(setup.nominal), p_(parameters), manifold_(manifold_from_setup(setup, parameters.manifold)) {}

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
  const double l_hat_rate = p_.adaptation.varsigma * inv_norm * weighted_s * H;  // eq. (43)

  const Vec3 desired_accel = m.Xddot_equivalent + m.gamma.acceleration + in.ref.acceleration;
  const Vec3 sw = switching(m.s, p_.switching.kind, p_.switching.boundary_layer);  // eq. (53) or sign
  const Vec3 tau_eq = equivalent_control(n, in.nu, rot_t, desired_accel);      // eq. (44), first part = (31)
  const Vec3 tau_sw = -n.inertia * (rot_t * (p_.adaptation.L0 * m.s + (D1_hat + p_.switching.rho) * sw));  // eq. (44)
  out.tau = tau_eq + tau_sw;
  out.sliding = m.s;
  const AntiWindupParameters& anti_windup = p_.anti_windup;
  const double depth = anti_windup.estimate == EstimateUnderSaturation::freeze
                           ? saturation_depth(anti_windup, actuator_of(in), out.tau).maxCoeff()
                           : 0.0;
  out.state_derivative[0] = estimate_rate(anti_windup, l_hat_rate, depth);
  if (out.signals) {
    write_manifold_signals(m, D1_hat, out.signals);
    if (anti_windup.estimate == EstimateUnderSaturation::freeze)
      out.signals[manifold_signal_count] = std::abs(out.state_derivative[0] - l_hat_rate);
  }
}

// The manifold's signals, then what the freeze of l_hat did (core/windup_signals.hpp) when in use.
std::vector<std::string> AdaptivePtNtsmc::signal_names() const {
  std::vector<std::string> names = manifold_signal_names("D1_hat");
  for (auto& n : windup_signal_names(p_.anti_windup, {.estimate = true})) names.push_back(n);
  return names;
}

std::vector<TimeEvent> AdaptivePtNtsmc::time_events() const {
  return {{"predefined_time", manifold_.parameters().predefined_time, EventRole::settling_bound}};
}

ParameterReport AdaptivePtNtsmc::parameters() const {
  ParameterReport r = parameter_report(p_);
  for (auto& entry : manifold_derived_report(manifold_)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory adaptive_pt_ntsmc_factory() {
  return controller_factory<AdaptivePtNtsmcParameters>(
      "adaptive-pt-ntsmc", "adaptive predefined-time NTSMC, eqs. (25)-(27), (41)-(44), (53)",
      [](const ControllerSetup& setup, const AdaptivePtNtsmcParameters& p) {
        return std::make_unique<AdaptivePtNtsmc>(setup, p);
      });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(adaptive_pt_ntsmc_factory)

}  // namespace usv
