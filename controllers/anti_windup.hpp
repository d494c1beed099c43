#pragma once
// Anti-windup for the states of a law that integrate while the actuators cannot deliver what is
// commanded: the integral of a manifold (the baselines' eq. 57) and adaptive estimates (b_hat of
// eq. 59, l_hat of eq. 43). Any controller, in-tree or a plugin, can use it: it needs the command,
// what the actuators deliver for it and their limits (ActuatorView, core/actuator.hpp), and the
// law's own map from a force deficit to its integral's coordinates.
//
// Schemes for an integral state x with the as-written rate f (eq. 57: x_dot = f):
//   none              x_dot = f                                          (as written, the default)
//   conditional       x_dot_j = (1 - sigma kappa_j) f_j while f_j drives x_j further from the value
//                     consistent with what the saturated axes deliver (f_j dx_j < 0, dx for the
//                     saturated axes' deficit); else f_j. kappa_j = |dx_j| / max_k |dx_k|: the entry
//                     the saturated axes act on most is frozen outright (sigma = 1), the others in
//                     proportion, so a weak coupling freezes little and the rate stays continuous
//   back_calculation  x_dot = f + k_b dx, dx the change of x that would, to first order, make the
//                     command equal the delivered force (k_b in 1/s; k_b = 0 is none)
//   clamp             x kept in [-x_lim, x_lim]: x_dot_j = 0 at the limit when f_j points outward,
//                     and the law reads x clamped to it
// An axis i is saturated when |tau_cmd,i| > c tau_lim,i (c = saturation_threshold, 1 by default:
// with the smooth eq. 60 the delivered force is then 0.76 tau_lim or less). Its depth of saturation
// sigma_i rises from 0 at c tau_lim,i to 1 at (c + w) tau_lim,i (w = saturation_band, 0.1 by
// default; w = 0 is a step), sigma = max_i sigma_i: a freeze that switched at once would make the
// right-hand side discontinuous at |tau_cmd,i| = c tau_lim,i, where the loop can slide along the
// switch and stall a variable-step solver.
//
// What the code computes, exactly (d = tau_applied - tau_cmd, the deficit, body frame; sigma_i the
// depth below; o the componentwise product). The law supplies its map L from a deficit to the change
// of its integral that removes it, linear in the deficit, and passes to integral_rate()
//   correction           dx   = L d
//   saturated_correction dx_s = L (sigma o d)
//   depth                sigma_max = max_i sigma_i
// and the schemes are
//   conditional       kappa_j = |dx_s,j| / max_k |dx_s,k| (no change when dx_s = 0);
//                     x_dot_j = (1 - sigma_max kappa_j) f_j   if f_j dx_s,j < 0,   else f_j
//   back_calculation  x_dot = f + k_b dx                        (the whole deficit, unweighted)
// For the baselines (FTSMC, AI-FTSMC, eqs. 57-59: s = omega_e + x, the bracket -K1 s - K2 sig(s)^mu
// - (switching) entering tau = M_n R^T bracket) L inverts the term of the bracket linear in x, -K1 x:
//   model form    L d = -K1^-1 R(psi) M_n^-1 d
//   literal form  L d = -K1^-1 R(psi) d          (tau = R^T bracket, without M_n)
// (controllers/ftsmc.cpp, baseline_integral_correction); the nonlinear terms of the bracket (K2 sig(s)^mu,
// the switching) are left out, so dx is that linear term's change, not the exact one.
// The PID of examples/plugin/pd_controller.cpp has tau = M_n R^T (... - Ki z): L d = -Ki^-1 R M_n^-1 d.
// Conditional integration moves the rate across the band within milliseconds: the adaptive methods
// resolve it (paper-5.2, AI-FTSMC: IAE_x 1.88586 from Adams 1e-6 to BDF 1e-10), fixed-step RK4 needs a
// step of 2.5e-4 s or less (2.5e-3 off at 1e-3 s; docs/REPRODUCTION.md).
//
// Adaptive estimates: `continue` (as written) or `freeze`: the estimate does not grow while an axis
// is saturated (a positive rate is scaled by 1 - sigma), since what the actuators withhold then
// enters the lumped disturbance the estimate is driven by, and a larger estimate only commands more.
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/core/windup_signals.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class AntiWindupScheme { none, conditional, back_calculation, clamp };
enum class EstimateUnderSaturation { keep_adapting, freeze };

// The words of the keys anti_windup and adaptation_when_saturated.
const Choices<AntiWindupScheme>& anti_windup_scheme_choices();
const Choices<EstimateUnderSaturation>& estimate_policy_choices();

// Which states of its law a controller's anti-windup keys are for: the keys of its section are
// anti_windup, anti_windup_gain, integral_limit (a law with an integral state),
// adaptation_when_saturated (a law with an adaptive estimate) and saturation_threshold,
// saturation_band (either).
struct WindupStates {
  bool integral = false;  // an integral state (eq. 57's, a PID's)
  bool estimate = false;  // an adaptive estimate (b_hat, l_hat)
  // What adaptation_when_saturated needs besides actuator limits to act (adaptive PT-NTSMC: a
  // non-zero varsigma, without which there is no adaptation to freeze).
  std::vector<UseTerm> estimate_acts_also_when = {};
};

struct AntiWindupParameters {
  AntiWindupScheme scheme = AntiWindupScheme::none;
  double gain = 5.0;                 // k_b of back_calculation, 1/s
  double saturation_threshold = 1.0;  // c: axis i saturated when |tau_cmd,i| > c tau_lim,i
  double saturation_band = 0.1;       // w: depth 1 from |tau_cmd,i| = (c + w) tau_lim,i on
  std::optional<Vec3> integral_limit;  // x_lim of clamp; unset: no limit
  EstimateUnderSaturation estimate = EstimateUnderSaturation::keep_adapting;

  // The keys for the law's states. Each declares what it acts through (used_when): the depth of
  // saturation needs actuator limits, back-calculation limits or a lag (run_property), so that a
  // value given for a run without them is refused; "none" is a choice among schemes only where
  // another scheme would act.
  template <class Archive>
  void serialize(Archive& a, const WindupStates& states) {
    if (states.integral) {
      a.choice("anti_windup", scheme, "none", anti_windup_scheme_choices(),
               "anti-windup of the integral state: none (as written), conditional integration, back-calculation or a "
               "clamp (controllers/anti_windup.hpp); conditional acts only with actuator limits, back_calculation with "
               "limits or a thruster lag")
          .used_when({{when("anti_windup", {"clamp"})},
                      {property(run_property::actuator_limits)},
                      {when("anti_windup", {"none", "back_calculation"}), property(run_property::actuator_lag)}});
      a.real("anti_windup_gain", gain, "5",
             "k_b of back-calculation: the integral is driven back at rate k_b toward the value consistent with the "
             "delivered force (0: none)",
             "1/s")
          .at_least(0.0)
          .used_when("anti_windup", {"back_calculation"});
      a.optional_vec3("integral_limit", integral_limit, "|integral_i| <= integral_limit_i with anti_windup = clamp",
                      "m/s, m/s, rad/s")
          .above(0.0)
          .used_when("anti_windup", {"clamp"});
    }
    if (states.estimate) {
      Field policy = a.choice("adaptation_when_saturated", estimate, "continue", estimate_policy_choices(),
                              "continue (as written), or freeze: the adaptive estimate does not grow while an axis is "
                              "saturated (acts only with actuator limits)");
      policy.used_when({{property(run_property::actuator_limits)}});
      for (const auto& term : states.estimate_acts_also_when) policy.also_needs(term);
    }
    // The depth of saturation enters conditional integration and the freeze of an estimate only.
    std::vector<UseClause> depth_users;
    if (states.integral) depth_users.push_back({when("anti_windup", {"conditional"})});
    if (states.estimate) depth_users.push_back({when("adaptation_when_saturated", {"freeze"})});
    a.real("saturation_threshold", saturation_threshold, "1",
           "c: axis i counts as saturated when |tau_cmd,i| > c tau_lim,i (for anti_windup = conditional and "
           "adaptation_when_saturated = freeze)")
        .above(0.0)
        .used_when(depth_users);
    a.real("saturation_band", saturation_band, "0.1",
           "w: the depth of saturation rises from 0 at c tau_lim to 1 at (c + w) tau_lim (0: a step)")
        .at_least(0.0)
        .used_when(depth_users);
  }
  // clamp needs integral_limit: throws ConfigError naming prefix + "anti_windup" otherwise.
  void check(const std::string& prefix) const;
};

const char* scheme_name(AntiWindupScheme scheme);

// sigma_i of each axis for this command (0 without a limit).
Vec3 saturation_depth(const AntiWindupParameters& p, const ActuatorView& actuator, const Vec3& tau_commanded);

// The integral the law reads: clamped to the limit with clamp, else the state itself.
Vec3 effective_integral(const AntiWindupParameters& p, const Vec3& state);

// x_dot under the scheme. rate: f as written; correction: dx for the whole deficit
// tau_applied - tau_cmd; saturated_correction: dx for the deficit weighted by the depth of
// saturation of each axis (depth o deficit); depth: max_i sigma_i.
Vec3 integral_rate(const AntiWindupParameters& p, const Vec3& state, const Vec3& rate, const Vec3& correction,
                   const Vec3& saturated_correction, double depth);

// The rate of an adaptive estimate under the policy, at depth max_i sigma_i.
double estimate_rate(const AntiWindupParameters& p, double rate, double depth);

// The signals of what the scheme did (core/windup_signals.hpp) a law with these settings writes:
// the integral's when its scheme is not none, the estimate's when it is frozen under saturation;
// none when the law runs as written.
std::vector<std::string> windup_signal_names(const AntiWindupParameters& p, const WindupStates& states);
// The largest change the scheme made to a rate: max_j |applied_j - written_j|.
double windup_correction(const Vec3& applied, const Vec3& written);

}  // namespace usv
USVTRACK_API_END
