#include "usvtrack/controllers/ftsmc.hpp"

#include "usvtrack/core/controller_registry.hpp"

namespace usv {

std::vector<ParameterSpec> fast_terminal_gain_specs() {
  auto K1 = vec3_param("K1", "20, 20, 20", "diagonal of K1 in eqs. (58)-(59), section 5.1");
  auto K2 = vec3_param("K2", "10, 10, 10", "diagonal of K2 in eqs. (58)-(59), section 5.1");
  auto mu = real_param("mu", "0.9", "mu of eqs. (58)-(59), section 5.1");
  auto form = choice_param("form", "mass_scaled", {"mass_scaled", "literal"},
                           "output map of eqs. (58)-(59): M_n J^T (bracket) or J^T (bracket) as printed (PAPER-NOTES note 5)");
  return {above(K1, 0.0), above(K2, 0.0), below(above(mu, 0.0), 1.0), form};
}

FastTerminalGains read_fast_terminal_gains(const ParameterView& p) {
  FastTerminalGains g;
  g.K1 = p.vec3("K1");
  g.K2 = p.vec3("K2");
  g.mu = p.real("mu");
  g.form = p.text("form") == "literal" ? BaselineForm::literal : BaselineForm::mass_scaled;
  return g;
}

Vec3 fast_terminal_reaching(const FastTerminalGains& g, const Vec3& s) {
  return -g.K1.cwiseProduct(s) - g.K2.cwiseProduct(sig(s, g.mu));  // eqs. (58)-(59)
}

Vec3 baseline_output(BaselineForm form, const Mat3& nominal_inertia, double psi, const Vec3& bracket) {
  const Vec3 literal = rotation(psi).transpose() * bracket;  // J^T(eta) = R^T(psi)
  return form == BaselineForm::literal ? literal : Vec3(nominal_inertia * literal);  // PAPER-NOTES note 5
}

const char* form_name(BaselineForm form) { return form == BaselineForm::literal ? "literal" : "mass_scaled"; }

Vec3 baseline_integral_correction(BaselineForm form, const Mat3& nominal_inertia, double psi, const Vec3& K1,
                                  const Vec3& deficit) {
  const Vec3 body = form == BaselineForm::literal ? deficit : Vec3(nominal_inertia.partialPivLu().solve(deficit));
  const Vec3 bracket = rotation(psi) * body;  // the bracket of eqs. (58)-(59) that the deficit amounts to
  return -bracket.cwiseQuotient(K1);
}

Vec3 baseline_integral_rate(const AntiWindupParameters& anti_windup, const ControlInput& in, BaselineForm form,
                            const Mat3& nominal_inertia, const Vec3& K1, const Vec3& state, const Vec3& integrand,
                            const Vec3& tau) {
  if (anti_windup.scheme == AntiWindupScheme::none) return integrand;
  const ActuatorView& actuator = actuator_of(in);
  const Vec3 deficit = actuator.applied(tau) - tau;
  const Vec3 depth = saturation_depth(anti_windup, actuator, tau);
  const double psi = in.eta[2];
  const Vec3 correction = baseline_integral_correction(form, nominal_inertia, psi, K1, deficit);
  const Vec3 saturated_correction =
      baseline_integral_correction(form, nominal_inertia, psi, K1, depth.cwiseProduct(deficit));
  return integral_rate(anti_windup, state, integrand, correction, saturated_correction, depth.maxCoeff());
}

Ftsmc::Ftsmc(const ControllerSetup& setup, const IntegralManifoldParameters& manifold, const FastTerminalGains& gains,
             double beta, Switching kind, double boundary_layer, const AntiWindupParameters& anti_windup)
    : nominal_(setup.nominal), manifold_(manifold), gains_(gains), beta_(beta), kind_(kind),
      boundary_layer_(boundary_layer), anti_windup_(anti_windup) {}

void Ftsmc::initial_state(double* state) const {
  for (int i = 0; i < 3; ++i) state[i] = 0.0;
}

void Ftsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const Vec3 state(in.state[0], in.state[1], in.state[2]);
  const Vec3 integral = effective_integral(anti_windup_, state);
  const Vec3 s = manifold_.s(omega_e, integral);                   // eq. (57)
  const Vec3 integrand = manifold_.integrand(eta_e, omega_e);      // eq. (57)

  const Vec3 bracket = fast_terminal_reaching(gains_, s) - beta_ * switching(s, kind_, boundary_layer_);  // eq. (58)
  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  out.tau = baseline_output(gains_.form, n.inertia, in.eta[2], bracket);  // eq. (58)
  out.sliding = s;
  const Vec3 rate =
      baseline_integral_rate(anti_windup_, in, gains_.form, n.inertia, gains_.K1, state, integrand, out.tau);
  for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
}

ParameterReport Ftsmc::parameters() const {
  const auto& m = manifold_.parameters();
  ParameterReport r{
      {"xi1", {m.xi1}, "", ""},
      {"xi2", {m.xi2}, "", ""},
      {"alpha1", {m.alpha1}, "", ""},
      {"alpha2", {m.alpha2()}, "", "2 alpha1 / (alpha1 + 1)"},
      {"K1", {gains_.K1[0], gains_.K1[1], gains_.K1[2]}, "", "diagonal"},
      {"K2", {gains_.K2[0], gains_.K2[1], gains_.K2[2]}, "", "diagonal"},
      {"mu", {gains_.mu}, "", ""},
      {"beta", {beta_}, "", "beta of eq. (58)"},
      {"switching", {}, kind_ == Switching::sat ? "sat" : "sign", ""},
      {"boundary_layer", {boundary_layer_}, "", "h of eq. (53)"},
      {"form", {}, form_name(gains_.form), "PAPER-NOTES note 5"},
  };
  for (auto& entry : anti_windup_report(anti_windup_, true, false)) r.push_back(std::move(entry));
  return r;
}

namespace {

ControllerFactory ftsmc_factory() {
  ControllerFactory f;
  f.name = "ftsmc";
  f.summary = "fast terminal SMC baseline of section 5.1, eqs. (57)-(58), (53)";
  f.parameters = integral_manifold_parameter_specs();
  for (auto& s : fast_terminal_gain_specs()) f.parameters.push_back(s);
  // beta is not given by the paper; 1 m/s^2 exceeds |M_n^{-1} d| of the section 5.1 disturbance (54).
  auto beta = real_param("beta", "1", "beta of eq. (58): switching gain (not given by the paper)");
  auto h = real_param("boundary_layer", "0.01", "h of the sat function, eq. (53)");
  // sat by default, as for PT-NTSMC (Remark 6): sign, as printed in eq. (58), chatters and
  // stalls a variable-step solver within the first second.
  auto kind = choice_param("switching", "sat", {"sat", "sign"}, "switching function: sat of eq. (53), or sign as printed in eq. (58)");
  f.parameters.push_back(above(beta, 0.0, false));
  f.parameters.push_back(used_when(above(h, 0.0), "switching", {"sat"}));
  f.parameters.push_back(used_when(kind, {{unless("beta", {"0"})}}));  // beta = 0: no switching term
  for (auto& s : anti_windup_parameter_specs(true, false)) f.parameters.push_back(s);
  f.create = [](const ControllerSetup& setup, const ParameterView& p) -> std::unique_ptr<Controller> {
    return std::make_unique<Ftsmc>(setup, read_integral_manifold_parameters(p), read_fast_terminal_gains(p),
                                   p.real("beta"), p.text("switching") == "sat" ? Switching::sat : Switching::sign,
                                   p.real("boundary_layer"), read_anti_windup_parameters(p, true, false));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(ftsmc_factory)

}  // namespace usv
