#include "usvtrack/controllers/ftsmc.hpp"

#include "usvtrack/core/controller_registry.hpp"

namespace usv {

const Choices<BaselineForm>& baseline_form_choices() {
  static const Choices<BaselineForm> choices{{"mass_scaled", BaselineForm::mass_scaled},
                                             {"literal", BaselineForm::literal}};
  return choices;
}

Vec3 fast_terminal_reaching(const FastTerminalGains& g, const Vec3& s) {
  return -g.K1.cwiseProduct(s) - g.K2.cwiseProduct(sig(s, g.mu));  // eqs. (58)-(59)
}

Vec3 baseline_output(BaselineForm form, const Mat3& nominal_inertia, double psi, const Vec3& bracket) {
  const Vec3 literal = rotation(psi).transpose() * bracket;  // J^T(eta) = R^T(psi)
  return form == BaselineForm::literal ? literal : Vec3(nominal_inertia * literal);  // PAPER-NOTES note 5
}

const char* form_name(BaselineForm form) {
  for (const auto& [word, value] : baseline_form_choices())
    if (value == form) return word.c_str();
  return "?";
}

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

Ftsmc::Ftsmc(const ControllerSetup& setup, const FtsmcParameters& parameters)
    : nominal_(setup.nominal), p_(parameters), manifold_(parameters.manifold) {}

void Ftsmc::initial_state(double* state) const {
  for (int i = 0; i < 3; ++i) state[i] = 0.0;
}

void Ftsmc::compute(const ControlInput& in, ControlOutput& out) const {
  const Vec3 eta_e = in.eta - in.ref.position;
  const Vec3 omega_e = in.eta_dot - in.ref.velocity;
  const Vec3 state(in.state[0], in.state[1], in.state[2]);
  const Vec3 integral = effective_integral(p_.anti_windup, state);
  const Vec3 s = manifold_.s(omega_e, integral);                   // eq. (57)
  const Vec3 integrand = manifold_.integrand(eta_e, omega_e);      // eq. (57)

  const Vec3 bracket =
      fast_terminal_reaching(p_.gains, s) - p_.beta * switching(s, p_.kind, p_.boundary_layer);  // eq. (58)
  RigidBodyTerms n;
  nominal_.evaluate(in.t, in.nu, n);
  out.tau = baseline_output(p_.gains.form, n.inertia, in.eta[2], bracket);  // eq. (58)
  out.sliding = s;
  const Vec3 rate =
      baseline_integral_rate(p_.anti_windup, in, p_.gains.form, n.inertia, p_.gains.K1, state, integrand, out.tau);
  for (int i = 0; i < 3; ++i) out.state_derivative[i] = rate[i];
}

ParameterReport Ftsmc::parameters() const {
  ParameterReport r = parameter_report(p_);
  r.push_back({"alpha2", {p_.manifold.alpha2()}, "", "2 alpha1 / (alpha1 + 1)"});
  return r;
}

namespace {

ControllerFactory ftsmc_factory() {
  return controller_factory<FtsmcParameters>(
      "ftsmc", "fast terminal SMC baseline of section 5.1, eqs. (57)-(58), (53)",
      [](const ControllerSetup& setup, const FtsmcParameters& p) { return std::make_unique<Ftsmc>(setup, p); });
}

}  // namespace

USVTRACK_REGISTER_CONTROLLER(ftsmc_factory)

}  // namespace usv
