#pragma once
// FTSMC, the first section 5.1 baseline (the paper's ref. [57]): the manifold (57) and
//   tau = M_n J^T(eta) ( -K1 s - K2 sig^mu(s) - beta sw(s) )     (58), mass-scaled (default)
//   tau =     J^T(eta) ( -K1 s - K2 sig^mu(s) - beta sw(s) )     (58), literal
// with J(eta) = R(psi) and sw = sat of eq. (53) (default) or sign (as printed). Read literally on
// Cybership II the loop's linearisation is unstable; with the bracket scaled by the nominal
// inertia it is an acceleration command (PAPER-NOTES note 5).
// The integral of eq. (57) is the controller's state (three entries); under input saturation it
// can be integrated with an anti-windup scheme (controllers/anti_windup.hpp), none by default.
#include <string>
#include <vector>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/controllers/sliding_integral_manifold.hpp"
#include "usvtrack/controllers/switching_choices.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/notation.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class BaselineForm { mass_scaled, literal };

// The words of the key form.
const Choices<BaselineForm>& baseline_form_choices();

// The part FTSMC and AI-FTSMC share: K1, K2, mu of eqs. (58)-(59) and the form of the output map.
struct FastTerminalGains {
  Vec3 K1 = Vec3::Constant(20.0);  // diagonal of K1
  Vec3 K2 = Vec3::Constant(10.0);  // diagonal of K2
  double mu = 0.9;                 // 0 < mu < 1
  BaselineForm form = BaselineForm::mass_scaled;

  template <class Archive>
  void serialize(Archive& a) {
    a.vec3("K1", K1, "20, 20, 20", "diagonal of K1 in eqs. (58)-(59), section 5.1").above(0.0);
    a.vec3("K2", K2, "10, 10, 10", "diagonal of K2 in eqs. (58)-(59), section 5.1").above(0.0);
    a.real("mu", mu, "0.9", "mu of eqs. (58)-(59), section 5.1").above(0.0).below(1.0);
    a.choice("form", form, "mass_scaled", baseline_form_choices(),
             "output map of eqs. (58)-(59): M_n J^T (bracket) or J^T (bracket) as printed (PAPER-NOTES note 5)");
  }
};

// FTSMC's section [ftsmc].
struct FtsmcParameters {
  IntegralManifoldParameters manifold;
  FastTerminalGains gains;
  double beta = 1.0;             // beta of eq. (58)
  double boundary_layer = 0.01;  // h of eq. (53)
  Switching kind = Switching::sat;
  AntiWindupParameters anti_windup;  // for the integral of eq. (57)

  template <class Archive>
  void serialize(Archive& a) {
    manifold.serialize(a);
    gains.serialize(a);
    // beta is not given by the paper; 1 m/s^2 exceeds |M_n^{-1} d| of the section 5.1 disturbance (54).
    a.real("beta", beta, "1", "beta of eq. (58): switching gain (not given by the paper)").at_least(0.0);
    a.real("boundary_layer", boundary_layer, "0.01", "h of the sat function, eq. (53)")
        .above(0.0)
        .used_when("switching", {"sat"});
    // sat by default, as for PT-NTSMC (Remark 6): sign, as printed in eq. (58), chatters and
    // stalls a variable-step solver within the first second.
    a.choice("switching", kind, "sat", switching_choices(),
             "switching function: sat of eq. (53), or sign as printed in eq. (58)")
        .used_when({{unless("beta", {"0"})}});  // beta = 0: no switching term
    anti_windup.serialize(a, {.integral = true});
  }
  void check(const std::string& prefix) const { anti_windup.check(prefix); }
};

// -K1 s - K2 sig^mu(s), the first two terms of the brackets of eqs. (58)-(59).
Vec3 fast_terminal_reaching(const FastTerminalGains& g, const Vec3& s);
// The output map of eqs. (58)-(59): J^T(eta) bracket, times M_n in the mass-scaled form.
Vec3 baseline_output(BaselineForm form, const Mat3& nominal_inertia, double psi, const Vec3& bracket);
const char* form_name(BaselineForm form);
// The change of the integral of eq. (57) that would, to first order, change the command by the
// body-frame deficit tau_applied - tau_cmd: the output map inverted (b = R M_n^-1 tau, or R tau in
// the literal form) and ds = -db / K1, the linear part of the reaching law; ds = d(integral).
Vec3 baseline_integral_correction(BaselineForm form, const Mat3& nominal_inertia, double psi, const Vec3& K1,
                                  const Vec3& deficit);
// The rate of the integral of eq. (57) under the anti-windup scheme, for the command tau.
Vec3 baseline_integral_rate(const AntiWindupParameters& anti_windup, const ControlInput& in, BaselineForm form,
                            const Mat3& nominal_inertia, const Vec3& K1, const Vec3& state, const Vec3& integrand,
                            const Vec3& tau);

class Ftsmc final : public Controller {
 public:
  Ftsmc(const ControllerSetup& setup, const FtsmcParameters& parameters);

  std::size_t state_size() const override { return 3; }
  std::vector<std::string> state_names() const override { return {"integral_x", "integral_y", "integral_psi"}; }
  void initial_state(double* state) const override;  // the integral of eq. (57) starts at 0

  void compute(const ControlInput& in, ControlOutput& out) const override;
  ParameterReport parameters() const override;

  const SlidingIntegralManifold& manifold() const { return manifold_; }

 private:
  const VesselModel& nominal_;
  FtsmcParameters p_;
  SlidingIntegralManifold manifold_;
};

}  // namespace usv
USVTRACK_API_END
