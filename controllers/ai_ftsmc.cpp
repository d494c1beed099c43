#include "usvtrack/controllers/ai_ftsmc.hpp"

#include <cmath>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/notation.hpp"

namespace usv {

double adaptive_gain_growth(const Vec3& eta_dot, double alpha2) {
  const double v = eta_dot.norm();
  return 1.0 + v + v * v + v * v * v + std::pow(v, alpha2);  // G under eq. (59), PAPER-NOTES note 5
}

AiFtsmc::AiFtsmc(const ControllerSetup& setup, const IntegralManifoldParameters& manifold,
                 const FastTerminalGains& gains, const AdaptiveGainParameters& adaptive,
                 const AntiWindupParameters& anti_windup)
    : nominal_(setup.nominal), manifold_(manifold), gains_(gains), adaptive_(adaptive), anti_windup_(anti_windup) {}

void AiFtsmc::initial_state(double* state) const {
  for (int i = 0; i < 3; ++i) state[i] = 0.0;  // the integral of eq. (57) starts at 0
  state[3] = adaptive_.b_hat0;
}

void AiFtsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const Vec3 state(in.state[0], in.state[1], in.state[2]);
  const Vec3 integral = effective_integral(anti_windup_, state);
  const double b_hat = in.state[3];
  const Vec3 s = manifold_.s(omega_e, integral);               // eq. (57)
  const Vec3 integrand = manifold_.integrand(eta_e, omega_e);  // eq. (57)

  const double G = adaptive_gain_growth(in.eta_dot, manifold_.parameters().alpha2());
  const double gamma = adaptive_.phi / (1.0 + G);  // eq. (59)
  const double s_norm = s.norm();
  const double b_hat_rate = -adaptive_.zeta1 * b_hat + adaptive_.zeta2 * s_norm * s_norm * G / (s_norm + gamma);  // eq. (59)

  const Vec3 sw = adaptive_.kind == AdaptiveSwitching::smooth ? Vec3(s / (s_norm + gamma))  // eq. (59)
                  : adaptive_.kind == AdaptiveSwitching::sign ? sign(s)
                                                              : sat(s, adaptive_.boundary_layer);  // eq. (53)
  const Vec3 bracket = fast_terminal_reaching(gains_, s) - b_hat * G * sw;  // eq. (59)
  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  out.tau = baseline_output(gains_.form, n.inertia, in.eta[2], bracket);  // eq. (59)
  out.sliding = s;
  const Vec3 rate =
      baseline_integral_rate(anti_windup_, in, gains_.form, n.inertia, gains_.K1, state, integrand, out.tau);
  for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
  const double depth = anti_windup_.estimate == EstimateUnderSaturation::freeze
                           ? saturation_depth(anti_windup_, actuator_of(in), out.tau).maxCoeff()
                           : 0.0;
  out.state_derivative[3] = estimate_rate(anti_windup_, b_hat_rate, depth);
  if (out.signals) {
    out.signals[0] = G;
    out.signals[1] = gamma;
  }
}

namespace {
const char* switching_name(AdaptiveSwitching k) {
  return k == AdaptiveSwitching::smooth ? "smooth" : k == AdaptiveSwitching::sign ? "sign" : "sat";
}
}  // namespace

ParameterReport AiFtsmc::parameters() const {
  const auto& m = manifold_.parameters();
  ParameterReport r{
      {"xi1", {m.xi1}, "", ""},
      {"xi2", {m.xi2}, "", ""},
      {"alpha1", {m.alpha1}, "", ""},
      {"alpha2", {m.alpha2()}, "", "2 alpha1 / (alpha1 + 1)"},
      {"K1", {gains_.K1[0], gains_.K1[1], gains_.K1[2]}, "", "diagonal"},
      {"K2", {gains_.K2[0], gains_.K2[1], gains_.K2[2]}, "", "diagonal"},
      {"mu", {gains_.mu}, "", ""},
      {"zeta1", {adaptive_.zeta1}, "", ""},
      {"zeta2", {adaptive_.zeta2}, "", ""},
      {"phi", {adaptive_.phi}, "", "gamma = phi / (1 + G)"},
      {"b_hat0", {adaptive_.b_hat0}, "", "b_hat(0)"},
      {"switching", {}, switching_name(adaptive_.kind), "smooth: s / (||s|| + gamma) of eq. (59)"},
      {"boundary_layer", {adaptive_.boundary_layer}, "", "h of eq. (53), used with switching = sat"},
      {"form", {}, form_name(gains_.form), "PAPER-NOTES note 5"},
  };
  for (auto& entry : anti_windup_report(anti_windup_, true, true)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory ai_ftsmc_factory() {
  ControllerFactory f;
  f.name = "ai-ftsmc";
  f.summary = "adaptive integral fast terminal SMC baseline of section 5.1, eqs. (57), (59)";
  f.parameters = integral_manifold_parameter_specs();
  for (auto& s : fast_terminal_gain_specs()) f.parameters.push_back(s);
  auto zeta1 = real_param("zeta1", "2", "zeta_1 of the b_hat law under eq. (59), section 5.1");
  auto zeta2 = real_param("zeta2", "0.01", "zeta_2 of the b_hat law under eq. (59), section 5.1");
  auto phi = real_param("phi", "0.1", "phi of gamma = phi / (1 + G) under eq. (59) (not given by the paper)");
  auto b_hat0 = real_param("b_hat0", "0", "b_hat(0) (not given by the paper)");
  auto kind = choice_param("switching", "smooth", {"smooth", "sign", "sat"},
                           "switching of eq. (59): smooth s / (||s|| + gamma) as printed, or sign, or sat of eq. (53)");
  auto h = real_param("boundary_layer", "0.01", "h of the sat function, eq. (53), used with switching = sat");
  f.parameters.push_back(above(zeta1, 0.0));
  f.parameters.push_back(above(zeta2, 0.0));
  f.parameters.push_back(above(phi, 0.0));
  f.parameters.push_back(above(b_hat0, 0.0, false));
  f.parameters.push_back(kind);
  f.parameters.push_back(used_when(above(h, 0.0), "switching", {"sat"}));
  for (auto& s : anti_windup_parameter_specs(true, true)) f.parameters.push_back(s);
  f.create = [](const ControllerSetup& setup, const ParameterView& p) -> std::unique_ptr<Controller> {
    AdaptiveGainParameters a;
    a.zeta1 = p.real("zeta1");
    a.zeta2 = p.real("zeta2");
    a.phi = p.real("phi");
    a.b_hat0 = p.real("b_hat0");
    const std::string& k = p.text("switching");
    a.kind = k == "sign" ? AdaptiveSwitching::sign : k == "sat" ? AdaptiveSwitching::sat : AdaptiveSwitching::smooth;
    a.boundary_layer = p.real("boundary_layer");
    return std::make_unique<AiFtsmc>(setup, read_integral_manifold_parameters(p), read_fast_terminal_gains(p), a,
                                     read_anti_windup_parameters(p, true, true));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(ai_ftsmc_factory)

}  // namespace usv
