#pragma once
// The stability claims of section 4, checked on one recorded run (a LyapunovTrace):
//   Theorem 1 (eqs. 28, 33-36): s(t) = 0 for all t, read against the boundary layer h of eq. (53)
//   V1 of eq. (33) never increases (eqs. 35-36), literally and outside the boundary layer
//   Assumption 2 / eq. (11): ||dbar_l|| <= l H with the controller's l
//   Theorem 2 (eqs. 37-40): X_i reaches 0 at T_0i; eta_e reaches 0 by T_c = max(T_0, T)
//   Lemma 2 (eq. 12) on V_2i of eq. (38): dV_2i/dt <= -c V_2i^eps and its settling bound
//   Theorem 3 (eqs. 45-52): dV3/dt <= -Upsilon V3^{1/2}, T_1 <= 2 V3^{1/2}(0) / Upsilon, with l
//     estimated from the run as the largest ||dbar_l|| / H
// Every claim gets a verdict; a claim that fails is reported with its margin, not hidden.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/studies/claims/lyapunov_trace.hpp"

namespace usv {

// holds: at every sample; holds within tolerance: up to the stated numerical tolerance; holds
// vacuously: it held, but the run never put it to the test in the way it speaks of (the bound it
// checks was weaker than trivial, or infinite); not exercised: the condition it speaks of never
// arose (s never left the layer), so it was not tested at all; violated: at the stated time and
// margin; inconclusive: a statistical claim whose confidence interval straddles its bound; not
// reached: the run ended before the claim could be decided; not applicable: the law has no such part;
// numerical: violated in the run as asked, but the excess shrinks (or vanishes) as the run is repeated
// at tighter solver settings, so it is the numerics' and not the method's (verify's confirmation).
enum class Verdict {
  holds,
  holds_within_tolerance,
  holds_vacuously,
  not_exercised,
  violated,
  inconclusive,
  not_reached,
  not_applicable,
  numerical
};
inline constexpr int verdict_count = 9;
const char* verdict_name(Verdict v);  // "holds", "holds within tolerance", ...
// Whether the verdict says the claim held (holds, within tolerance, vacuously).
bool verdict_holds(Verdict v);

// One run of a violated claim's confirmation: the solver settings it ran at and what the claim
// gave there. The first is the run as asked.
struct ConfirmationRun {
  double rtol = 0.0, atol = 0.0;
  double step = 0.0;             // solver.step (the fixed step of rk4; the adaptive methods ignore it)
  double output_interval = 0.0;  // simulation.output_interval: the sampling of the signals checked
  std::string status;            // "completed", or why the run did not give a verdict
  std::optional<Verdict> verdict;
  double excess = std::numeric_limits<double>::quiet_NaN();  // -margin while violated, 0 once it holds
};

// A violated verdict confirmed, or shown numerical, by repeating the run at tighter settings.
struct Confirmation {
  std::string rule;                   // how the conclusion follows from the runs
  std::vector<ConfirmationRun> runs;  // as asked, then tighter
  std::string conclusion;             // "numerical", "confirmed" or "unconfirmed" (no tighter run gave a verdict)
  std::string summary;                // in words, with the excesses and the tolerances
};

struct ClaimResult {
  std::string name;        // e.g. "theorem1.sliding_mode"
  std::string statement;   // what is claimed, in words
  std::string inequality;  // what was checked, as an inequality over the run
  std::string equations;   // "(28), (33)-(36)"
  std::vector<std::pair<std::string, double>> measured;
  std::vector<std::pair<std::string, double>> bound;
  Verdict verdict = Verdict::not_applicable;
  double margin = std::numeric_limits<double>::quiet_NaN();  // bound - measured; < 0 when violated
  std::string margin_unit;
  std::optional<double> time;  // where the worst case occurred (or when it was reached)
  std::string tolerance;       // which numerical tolerance a "holds within tolerance" used
  std::string note;
  std::optional<Confirmation> confirmation;  // for a claim violated in the run as asked
};

// Everything about the run that the claims need besides the trace.
struct ClaimContext {
  ManifoldParameters manifold;
  ManifoldSolution solution;
  Switching switching = Switching::sat;
  double boundary_layer = 0.01;  // h of eq. (53)
  double rho = 0.01;
  std::optional<double> configured_l;  // l of eq. (11) given to PT-NTSMC
  bool adaptive = false;
  double varsigma = 0.0;  // eq. (43)
  double L0 = 0.0;        // eq. (44)
  double t0 = 0.0, t_end = 0.0;
  bool completed = true;
  Vec3 convergence_tolerance = Vec3::Constant(1e-3);  // per DOF: |eta_e,i| (and |X_i|) below it reads as 0
  double sign_s_tolerance = 1e-6;       // |s_i| below this reads as 0 when sw = sign
};

struct VerifyTolerances {
  static constexpr double s_initial = 1e-8;  // |s_i(0)|: eq. (41) is solved by bisection to round-off
  static constexpr double V3_relative = 1e-6;  // V3 below this fraction of V3(0) reads as settled
  static constexpr double lemma2_relative = 1e-9;  // relative round-off of eq. (12)'s two sides
  static constexpr double upsilon_round_off = 1e-9;  // |Upsilon| below this is 0 (Upsilon(0) = 0 since s(0) = 0)
};

// Per-sample quantities of Theorem 3 for a given l (eqs. 45, 46, 50, 52).
struct AdaptiveSeries {
  double l = 0.0;
  std::vector<double> V3, dV3, Theta_min, Lambda, Upsilon;
};
AdaptiveSeries adaptive_series(const LyapunovTrace& trace, const ClaimContext& ctx, double l);
// l estimated from the run: the largest ||dbar_l|| / H seen (eq. 11).
double estimated_disturbance_bound(const LyapunovTrace& trace);
// The same without what the actuator withholds (eq. 60): the plant's mismatch and the external load alone.
double estimated_disturbance_bound_without_saturation(const LyapunovTrace& trace);

// Lemma 2 applied to V_2i (eq. 40): c_i = A_i e^{-B V_2i(0)^{gamma/2}}, eps = (alpha + 1) / (2 alpha).
struct Lemma2Constants {
  double c = 0.0, eps = 0.0, settling_bound = 0.0;
};
Lemma2Constants lemma2_for_X(const ManifoldParameters& p, double a, double X0);

std::vector<ClaimResult> evaluate_theorem1(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<ClaimResult> evaluate_v1(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<ClaimResult> evaluate_disturbance_bound(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<ClaimResult> evaluate_theorem2(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<ClaimResult> evaluate_lemma2(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<ClaimResult> evaluate_theorem3(const LyapunovTrace& trace, const ClaimContext& ctx);
// All of the above, in order.
std::vector<ClaimResult> evaluate_run_claims(const LyapunovTrace& trace, const ClaimContext& ctx);

// The time after which |value(k)| stays below band (linear interpolation between samples),
// or empty when the last sample is above it.
std::optional<double> settling_time_in_band(const std::vector<double>& t, const std::vector<double>& value,
                                            double band);

}  // namespace usv
