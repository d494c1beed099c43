#include "usvtrack/controllers/ai_ftsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace usv {

double adaptive_gain_growth(const Vec3& eta_dot, double alpha2) {
  const double v = eta_dot.norm();
  return 1.0 + v + v * v + v * v * v + std::pow(v, alpha2);  // G under eq. (59), PAPER-NOTES note 5
}

const Choices<AdaptiveSwitching>& adaptive_switching_choices() {
  static const Choices<AdaptiveSwitching> choices{
      {"smooth", AdaptiveSwitching::smooth}, {"sign", AdaptiveSwitching::sign}, {"sat", AdaptiveSwitching::sat}};
  return choices;
}

AiFtsmc::AiFtsmc(const ControllerSetup& setup, const AiFtsmcParameters& parameters)
    : nominal_(setup.nominal), p_(parameters), manifold_(parameters.manifold) {}

void AiFtsmc::initial_state(double* state) const {
  for (int i = 0; i < 3; ++i) state[i] = 0.0;  // the integral of eq. (57) starts at 0
  state[3] = p_.adaptive.b_hat0;
}

void AiFtsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const Vec3 state(in.state[0], in.state[1], in.state[2]);
  const Vec3 integral = effective_integral(p_.anti_windup, state);
  const double b_hat = in.state[3];
  const Vec3 s = manifold_.s(omega_e, integral);               // eq. (57)
  const Vec3 integrand = manifold_.integrand(eta_e, omega_e);  // eq. (57)

  const double G = adaptive_gain_growth(in.eta_dot, manifold_.parameters().alpha2());
  const double gamma = p_.adaptive.phi / (1.0 + G);  // eq. (59)
  const double s_norm = s.norm();
  const double b_hat_rate = -p_.adaptive.zeta1 * b_hat + p_.adaptive.zeta2 * s_norm * s_norm * G / (s_norm + gamma);  // eq. (59)

  const Vec3 sw = p_.adaptive.kind == AdaptiveSwitching::smooth ? Vec3(s / (s_norm + gamma))  // eq. (59)
                  : p_.adaptive.kind == AdaptiveSwitching::sign ? sign(s)
                                                              : sat(s, p_.adaptive.boundary_layer);  // eq. (53)
  const Vec3 bracket = fast_terminal_reaching(p_.gains, s) - b_hat * G * sw;  // eq. (59)
  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  out.tau = baseline_output(p_.gains.form, n.inertia, in.eta[2], bracket);  // eq. (59)
  out.sliding = s;
  const Vec3 rate =
      baseline_integral_rate(p_.anti_windup, in, p_.gains.form, n.inertia, p_.gains.K1, state, integrand, out.tau);
  for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
  const AntiWindupParameters& anti_windup = p_.anti_windup;
  const double depth = anti_windup.estimate == EstimateUnderSaturation::freeze
                           ? saturation_depth(anti_windup, actuator_of(in), out.tau).maxCoeff()
                           : 0.0;
  out.state_derivative[3] = estimate_rate(anti_windup, b_hat_rate, depth);
  if (out.signals) {
    out.signals[0] = G;
    out.signals[1] = gamma;
  }
}

ParameterReport AiFtsmc::parameters() const {
  ParameterReport r = parameter_report(p_);
  r.push_back({"alpha2", {p_.manifold.alpha2()}, "", "2 alpha1 / (alpha1 + 1)"});
  return r;
}

namespace {

ControllerFactory ai_ftsmc_factory() {
  return controller_factory<AiFtsmcParameters>(
      "ai-ftsmc", "adaptive integral fast terminal SMC baseline of section 5.1, eqs. (57), (59)",
      [](const ControllerSetup& setup, const AiFtsmcParameters& p) { return std::make_unique<AiFtsmc>(setup, p); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(ai_ftsmc_factory)

}  // namespace usv
