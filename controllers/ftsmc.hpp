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
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/notation.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class BaselineForm { mass_scaled, literal };

// The part FTSMC and AI-FTSMC share: K1, K2, mu of eqs. (58)-(59) and the form of the output map.
struct FastTerminalGains {
  Vec3 K1 = Vec3::Constant(20.0);  // diagonal of K1
  Vec3 K2 = Vec3::Constant(10.0);  // diagonal of K2
  double mu = 0.9;                 // 0 < mu < 1
  BaselineForm form = BaselineForm::mass_scaled;
};

std::vector<ParameterSpec> fast_terminal_gain_specs();
FastTerminalGains read_fast_terminal_gains(const ParameterView& p);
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
  Ftsmc(const ControllerSetup& setup, const IntegralManifoldParameters& manifold, const FastTerminalGains& gains,
        double beta, Switching kind, double boundary_layer, const AntiWindupParameters& anti_windup = {});

  std::size_t state_size() const override { return 3; }
  std::vector<std::string> state_names() const override { return {"integral_x", "integral_y", "integral_psi"}; }
  void initial_state(double* state) const override;  // the integral of eq. (57) starts at 0

  void compute(const ControlInput& in, ControlOutput& out) const override;
  ParameterReport parameters() const override;

  const SlidingIntegralManifold& manifold() const { return manifold_; }

 private:
  const VesselModel& nominal_;
  SlidingIntegralManifold manifold_;
  FastTerminalGains gains_;
  double beta_;
  Switching kind_;
  double boundary_layer_;
  AntiWindupParameters anti_windup_;
};

}  // namespace usv
USVTRACK_API_END
