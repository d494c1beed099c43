#include "usvtrack/studies/claims/claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "usvtrack/core/parameters.hpp"

namespace usv {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const char* dof_names[3] = {"x", "y", "psi"};

std::vector<double> times(const LyapunovTrace& tr) {
  std::vector<double> t;
  t.reserve(tr.samples.size());
  for (const auto& s : tr.samples) t.push_back(s.t);
  return t;
}

// Length of the sample interval k stands for (half-way to its neighbours), for time fractions.
double sample_weight(const std::vector<double>& t, std::size_t k) {
  if (t.size() < 2) return 0.0;
  const double lo = k == 0 ? t[0] : 0.5 * (t[k - 1] + t[k]);
  const double hi = k + 1 == t.size() ? t[k] : 0.5 * (t[k] + t[k + 1]);
  return hi - lo;
}

double resolution(const std::vector<double>& t) { return t.size() >= 2 ? t[1] - t[0] : 0.0; }

std::string text(double v) { return format_real(v); }

ClaimResult claim(std::string name, std::string statement, std::string equations) {
  ClaimResult c;
  c.name = std::move(name);
  c.statement = std::move(statement);
  c.equations = std::move(equations);
  return c;
}

double s_layer(const ClaimContext& ctx) {
  return ctx.switching == Switching::sat ? ctx.boundary_layer : ctx.sign_s_tolerance;
}

std::string layer_text(const ClaimContext& ctx) {
  if (ctx.switching == Switching::sat)
    return "|s_i| <= h = " + text(ctx.boundary_layer) +
           ", the boundary layer of eq. (53): with sat in place of sign, s = 0 is kept only up to the layer";
  return "|s_i| <= " + text(ctx.sign_s_tolerance) + " (numerical: sw = sign, s = 0 up to the integration error)";
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::holds_within_tolerance: return "holds within tolerance";
    case Verdict::holds_vacuously: return "holds vacuously";
    case Verdict::not_exercised: return "not exercised";
    case Verdict::violated: return "violated";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::not_reached: return "not reached";
    case Verdict::not_applicable: return "not applicable";
    case Verdict::numerical: return "numerical";
  }
  return "?";
}

bool verdict_holds(Verdict v) {
  return v == Verdict::holds || v == Verdict::holds_within_tolerance || v == Verdict::holds_vacuously;
}

std::optional<double> settling_time_in_band(const std::vector<double>& t, const std::vector<double>& value,
                                            double band) {
  if (t.empty()) return std::nullopt;
  std::optional<std::size_t> last_out;
  for (std::size_t k = 0; k < value.size(); ++k)
    if (!(std::abs(value[k]) < band)) last_out = k;
  if (!last_out) return t.front();
  const std::size_t k = *last_out;
  if (k + 1 >= t.size()) return std::nullopt;
  const double a = std::abs(value[k]), b = std::abs(value[k + 1]);
  const double frac = a > b ? (a - band) / (a - b) : 0.0;  // linear crossing of the band's edge
  return t[k] + frac * (t[k + 1] - t[k]);
}

double estimated_disturbance_bound(const LyapunovTrace& trace) {
  double l = 0.0;
  for (const auto& s : trace.samples) l = std::max(l, s.d_l.norm() / s.H);  // eq. (11): ||dbar_l|| <= l H
  return l;
}

double estimated_disturbance_bound_without_saturation(const LyapunovTrace& trace) {
  double l = 0.0;
  for (const auto& s : trace.samples) l = std::max(l, (s.d_l - s.saturation_deficit).norm() / s.H);
  return l;
}

Lemma2Constants lemma2_for_X(const ManifoldParameters& p, double a, double X0) {
  // eq. (40): dV_2i/dt = -A e^{-B V_2i^{gamma/2}} V_2i^{(alpha+1)/(2 alpha)}. V_2i decreases, so
  // e^{-B V^{gamma/2}} >= e^{-B V(0)^{gamma/2}}, which puts (40) in the form (12) with
  // c = A e^{-B V(0)^{gamma/2}}, eps = (alpha + 1) / (2 alpha) in (1/2, 1).
  const double gamma = p.gamma();
  const double A = std::pow(2.0, (p.alpha + 1.0) / (2.0 * p.alpha)) * std::pow(a, 1.0 / p.alpha);
  const double B = std::pow(2.0, gamma / 2.0) * p.b / p.alpha;
  const double V0 = 0.5 * X0 * X0;
  Lemma2Constants k;
  k.eps = (p.alpha + 1.0) / (2.0 * p.alpha);
  k.c = A * std::exp(-B * std::pow(V0, gamma / 2.0));
  k.settling_bound = std::pow(V0, 1.0 - k.eps) / (k.c * (1.0 - k.eps));  // Lemma 2
  return k;
}

AdaptiveSeries adaptive_series(const LyapunovTrace& trace, const ClaimContext& ctx, double l) {
  AdaptiveSeries a;
  a.l = l;
  const double alpha = ctx.manifold.alpha;
  for (const auto& s : trace.samples) {
    const double dl = s.l_hat - l;
    a.V3.push_back(0.5 * s.s.squaredNorm() + 0.5 * alpha * l * dl * dl);   // eq. (45)
    a.dV3.push_back(s.s.dot(s.s_dot) + alpha * l * dl * s.l_hat_dot);      // eq. (46), first line
    const double excess = s.Minv_d_l.norm() - ctx.rho - s.Minv_norm * l * s.H;
    double theta_min = inf, weighted = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double w = std::pow(std::abs(s.Xdot[i]), alpha - 1.0);
      theta_min = std::min(theta_min, -alpha * w * excess);                 // eq. (50), Theta
      weighted += w * std::abs(s.s[i]);
    }
    const double lambda = alpha * (1.0 - l * ctx.varsigma) * weighted * s.Minv_norm * s.H;  // eq. (50), Lambda
    a.Theta_min.push_back(theta_min);
    a.Lambda.push_back(lambda);
    a.Upsilon.push_back(std::min(std::sqrt(2.0) * theta_min, std::sqrt(2.0) / std::sqrt(alpha * l) * lambda));  // eq. (52)
  }
  return a;
}

std::vector<ClaimResult> evaluate_theorem1(const LyapunovTrace& trace, const ClaimContext& ctx) {
  const auto t = times(trace);
  const double layer = s_layer(ctx);
  double sup2 = 0.0, supinf = 0.0, t_sup = ctx.t0, inside = 0.0, total = 0.0;
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const Vec3& s = trace.samples[k].s;
    const double n_inf = s.cwiseAbs().maxCoeff();
    sup2 = std::max(sup2, s.norm());
    if (n_inf > supinf) {
      supinf = n_inf;
      t_sup = t[k];
    }
    const double w = sample_weight(t, k);
    total += w;
    if (n_inf <= layer) inside += w;
  }
  ClaimResult c = claim("theorem1.sliding_mode", "s(t) = 0 for all t (global sliding mode)", "(25), (28), (33)-(36)");
  c.inequality = "max over t and i of |s_i(t)| <= " + std::string(ctx.switching == Switching::sat ? "h" : "eps_s");
  c.measured = {{"sup_norm_s", sup2}, {"sup_abs_s_i", supinf}, {"fraction_of_time_inside_layer", total > 0 ? inside / total : 1.0}};
  c.bound = {{"abs_s_i", layer}};
  c.time = t_sup;
  c.margin = layer - supinf;
  c.tolerance = layer_text(ctx);
  c.verdict = supinf == 0.0 ? Verdict::holds : supinf <= layer ? Verdict::holds_within_tolerance : Verdict::violated;
  if (c.verdict == Verdict::violated)
    c.note = "s leaves the layer: the switching term does not dominate the lumped disturbance there";

  ClaimResult c0 = claim("theorem1.initial_sliding", "s(0) = 0: the manifold passes through the initial state",
                         "(28), (41)");
  c0.inequality = "max_i |s_i(0)| <= " + text(VerifyTolerances::s_initial);
  const double s0 = trace.samples.empty() ? 0.0 : trace.samples.front().s.cwiseAbs().maxCoeff();
  c0.measured = {{"abs_s_i_at_0", s0}};
  c0.bound = {{"abs_s_i", VerifyTolerances::s_initial}};
  c0.time = ctx.t0;
  c0.margin = VerifyTolerances::s_initial - s0;
  c0.tolerance = "|s_i(0)| <= " + text(VerifyTolerances::s_initial) + " (eq. 41 solved by bisection)";
  c0.verdict = s0 == 0.0 ? Verdict::holds
               : s0 <= VerifyTolerances::s_initial ? Verdict::holds_within_tolerance
                                                   : Verdict::violated;
  return {c0, c};
}

std::vector<ClaimResult> evaluate_v1(const LyapunovTrace& trace, const ClaimContext& ctx) {
  const auto t = times(trace);
  const double layer = s_layer(ctx);
  double max_dV1 = -inf, t_max = ctx.t0, time_rising = 0.0, ascent = 0.0, supV1 = 0.0;
  double max_out = -inf, t_out = ctx.t0, time_outside = 0.0;
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const auto& s = trace.samples[k];
    const double w = sample_weight(t, k);
    supV1 = std::max(supV1, s.V1);
    if (s.dV1 > max_dV1) {
      max_dV1 = s.dV1;
      t_max = s.t;
    }
    if (s.dV1 > 0.0) {
      time_rising += w;
      ascent += w * s.dV1;
    }
    bool outside = false;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(s.s[i]) <= layer) continue;
      outside = true;
      const double rate = s.s[i] * s.s_dot[i];  // d(s_i^2 / 2)/dt
      if (rate > max_out) {
        max_out = rate;
        t_out = s.t;
      }
    }
    if (outside) time_outside += w;
  }
  const double V1_tolerance = 1.5 * ctx.sign_s_tolerance * ctx.sign_s_tolerance;

  ClaimResult c = claim("lyapunov.V1_nonincreasing", "dV1/dt = s^T s_dot <= 0 along the run, V1 = s^T s / 2",
                        "(33)-(36)");
  c.inequality = "s(t)^T s_dot(t) <= 0 at every sample";
  c.measured = {{"max_dV1_dt", max_dV1}, {"time_with_dV1_dt_positive", time_rising},
                {"integral_of_positive_dV1_dt", ascent}, {"sup_V1", supV1}};
  c.bound = {{"dV1_dt", 0.0}};
  c.time = t_max;
  c.margin = -max_dV1;
  c.margin_unit = std::string("1/s (units of V1 per second)");
  c.tolerance = "total rise of V1 <= 3/2 (" + text(ctx.sign_s_tolerance) + ")^2, what |s_i| <= " +
                text(ctx.sign_s_tolerance) + " allows";
  c.verdict = max_dV1 <= 0.0 ? Verdict::holds
              : ascent <= V1_tolerance ? Verdict::holds_within_tolerance
                                       : Verdict::violated;
  if (c.verdict == Verdict::violated && ctx.switching == Switching::sat)
    c.note = "with sat in place of sign (eq. 53) the switching term is s/h inside the layer, which cannot dominate "
             "the disturbance as eq. (36) needs: V1 rises until |s_i| nears the layer";

  ClaimResult o = claim("lyapunov.V1_outside_layer",
                        "d(s_i^2/2)/dt <= 0 whenever |s_i| is outside the layer (what eq. 36 gives with sat)",
                        "(35), (36), (53)");
  o.inequality = "s_i(t) s_dot_i(t) <= 0 at every sample with |s_i(t)| > " +
                 std::string(ctx.switching == Switching::sat ? "h" : "eps_s");
  o.measured = {{"max_s_i_sdot_i_outside", max_out == -inf ? 0.0 : max_out}, {"time_outside_layer", time_outside}};
  o.bound = {{"s_i_sdot_i", 0.0}};
  o.tolerance = layer_text(ctx);
  if (max_out == -inf) {
    o.verdict = Verdict::not_exercised;
    o.note = "s never left the layer, so the condition was never tested";
  } else {
    o.time = t_out;
    o.margin = -max_out;
    o.verdict = max_out <= 0.0 ? Verdict::holds : Verdict::violated;
  }
  return {c, o};
}

std::vector<ClaimResult> evaluate_disturbance_bound(const LyapunovTrace& trace, const ClaimContext& ctx) {
  double l_req = 0.0, t_req = ctx.t0, dominance = -inf, t_dom = ctx.t0, deficit = 0.0;
  for (const auto& s : trace.samples) {
    const double r = s.d_l.norm() / s.H;
    if (r > l_req) {
      l_req = r;
      t_req = s.t;
    }
    deficit = std::max(deficit, s.saturation_deficit.norm());
    const double l_now = ctx.configured_l ? *ctx.configured_l : s.l_hat;  // eq. (32), or eq. (42) with l_hat
    if (std::isfinite(l_now)) {
      const double excess = s.Minv_d_l.norm() - s.Minv_norm * l_now * s.H;  // eq. (35): must be < rho
      if (excess > dominance) {
        dominance = excess;
        t_dom = s.t;
      }
    }
  }
  ClaimResult c = claim("assumption2.disturbance_bound",
                        "||dbar_l|| <= D_l = l H along the run (dbar_l of eq. 7 from plant and nominal model)",
                        "(7), (11), (35)");
  c.inequality = "||dbar_l(t)|| <= l H(t) at every sample, i.e. l_required = max_t ||dbar_l|| / H <= l";
  c.measured = {{"l_required", l_req},
                {"l_required_without_saturation_deficit", estimated_disturbance_bound_without_saturation(trace)},
                {"max_saturation_deficit_norm", deficit}};
  c.time = t_req;
  c.note = "l_required is the largest ||dbar_l|| / H seen; dbar_l includes what the actuator withholds (eq. 60)";
  if (ctx.configured_l) {
    c.bound = {{"l", *ctx.configured_l}};
    c.margin = *ctx.configured_l - l_req;
    c.verdict = l_req <= *ctx.configured_l ? Verdict::holds : Verdict::violated;
  } else {
    c.verdict = Verdict::not_applicable;
    c.note += "; the law has no fixed l (adaptive: see theorem3)";
  }
  if (dominance == -inf) return {c};

  // What the proof of Theorem 1 uses from (11) is weaker: eq. (35) needs
  // ||Mbar_n^{-1} dbar_l|| < D_1 + rho with D_1 = ||M_n^{-1}|| l H, and ||M_n^{-1} d|| <= ||M_n^{-1}|| ||d||.
  ClaimResult d = claim("eq35.switching_dominates",
                        "||Mbar_n^{-1} dbar_l|| < D_1 + rho, D_1 = ||M_n^{-1}|| l H: the switching gain exceeds the "
                        "disturbance it must reject",
                        ctx.configured_l ? "(32), (35)" : "(42), (44), (46)");
  if (!ctx.configured_l) d.note = "D_1 with the adaptive estimate l_hat(t) of eq. (42) in place of l";
  d.inequality = "max_t (||Mbar_n^{-1} dbar_l|| - D_1) < rho";
  d.measured = {{"max_norm_Minv_d_l_minus_D1", dominance}};
  d.bound = {{"rho", ctx.rho}};
  d.margin = ctx.rho - dominance;
  d.margin_unit = std::string("m/s^2 (acceleration)");
  d.time = t_dom;
  d.verdict = dominance < ctx.rho ? Verdict::holds : Verdict::violated;
  return {c, d};
}

std::vector<ClaimResult> evaluate_theorem2(const LyapunovTrace& trace, const ClaimContext& ctx) {
  std::vector<ClaimResult> out;
  const auto t = times(trace);
  const double dt = resolution(t);
  const auto& p = ctx.manifold;
  double T0 = 0.0;
  for (int i = 0; i < 3; ++i) T0 = std::max(T0, ctx.solution.predicted_T0[i]);
  const double Tc = std::max(T0, p.predefined_time);  // Theorem 2

  for (int i = 0; i < 3; ++i) {
    const double eps = ctx.convergence_tolerance[i];  // X_i is in the unit of DOF i's error
    std::vector<double> X;
    for (const auto& s : trace.samples) X.push_back(s.X[i]);
    const double T0i = ctx.solution.predicted_T0[i];
    const double X0 = ctx.solution.X0[i];
    // The ODE (37) is autonomous, so the time from |X| = eps to 0 is T_0 evaluated at eps.
    const double T_eps = std::abs(X0) > eps ? T0i - PredefinedTimeManifold::settling_time(p, ctx.solution.a[i], eps) : 0.0;
    const auto measured = settling_time_in_band(t, X, eps);
    ClaimResult c = claim(std::string("theorem2.X_settling.") + dof_names[i],
                          std::string("X_") + dof_names[i] + " reaches 0 at T_0i = alpha (e^{(b/alpha)|X_i(0)|^gamma} - 1) / (b gamma a_i^{1/alpha})",
                          "(37)-(40)");
    c.inequality = "the time |X_i| enters the band for good <= T_0i minus the time eq. (37) needs from the band's "
                   "edge to 0, plus one output interval";
    c.measured = {{"time_into_band", measured ? *measured : std::numeric_limits<double>::quiet_NaN()},
                  {"abs_X_at_end", X.empty() ? 0.0 : std::abs(X.back())}};
    c.bound = {{"T0i", T0i}, {"predicted_time_into_band", T_eps}};
    c.tolerance = "|X_i| < " + text(eps) + " reads as 0; time resolution " + text(dt) + " s (output interval)";
    c.margin_unit = std::string("s");
    if (!measured) {
      if (ctx.t_end < T0i) {
        c.verdict = Verdict::not_reached;
        c.note = "the run ended at t = " + text(ctx.t_end) + " s, before T_0i";
      } else {
        c.verdict = Verdict::violated;
        double sup_after = 0.0;
        for (std::size_t k = 0; k < t.size(); ++k)
          if (t[k] >= T0i) sup_after = std::max(sup_after, std::abs(X[k]));
        c.margin = eps - sup_after;
        c.margin_unit = std::string("|X_i| (band minus the largest |X_i| after T_0i)");
        c.note = "X_i is not inside the band at the end of the run";
      }
    } else {
      c.time = *measured;
      c.margin = T_eps - *measured;
      c.verdict = *measured <= T_eps + dt ? Verdict::holds_within_tolerance : Verdict::violated;
      c.note = "measured minus predicted time into the band: " + text(*measured - T_eps) + " s" +
               (*measured <= T0i ? " (inside the band before T_0i)" : " (after T_0i)");
    }
    out.push_back(c);
  }

  for (int i = 0; i < 3; ++i) {
    const double eps = ctx.convergence_tolerance[i];
    ClaimResult c = claim(std::string("theorem2.eta_e_settling.") + dof_names[i],
                          std::string("eta_e,") + dof_names[i] + " reaches 0 by T_c = max(T_0, T) and stays there",
                          "(27), (37)-(40)");
    c.inequality = "t_s <= T_c and |eta_e,i(t)| < band for every sample t >= T_c";
    double sup_after = 0.0;
    bool any_after = false;
    for (const auto& s : trace.samples)
      if (s.t >= Tc) {
        any_after = true;
        sup_after = std::max(sup_after, std::abs(s.eta_e[i]));
      }
    const auto& conv = trace.eta_e_convergence[i];
    c.measured = {{"convergence_time", conv ? *conv : std::numeric_limits<double>::quiet_NaN()},
                  {"sup_abs_eta_e_after_Tc", any_after ? sup_after : std::numeric_limits<double>::quiet_NaN()}};
    c.bound = {{"T_c", Tc}, {"abs_eta_e", eps}};
    c.tolerance = std::string("|eta_e,i| < ").append(text(eps)).append(" reads as 0 (crossings located by the integrator's rootfinding)");
    c.margin_unit = std::string("s");
    if (ctx.t_end < Tc || !any_after) {
      c.verdict = Verdict::not_reached;
      c.note = "the run ended at t = " + text(ctx.t_end) + " s, before T_c";
    } else if (!conv) {
      c.verdict = Verdict::violated;
      c.margin = eps - sup_after;
      c.margin_unit = std::string("rad or m (band minus the largest |eta_e,i| after T_c)");
      c.note = "eta_e,i is outside the band at the end of the run";
    } else {
      c.time = *conv;
      c.margin = Tc - *conv;
      c.verdict = *conv <= Tc && sup_after < eps ? Verdict::holds_within_tolerance : Verdict::violated;
      if (*conv <= Tc && !(sup_after < eps)) {
        // In time, but a sample after T_c is outside the band: the margin is the band's, which fails.
        c.margin = eps - sup_after;
        c.margin_unit = std::string("rad or m (band minus the largest |eta_e,i| after T_c)");
      }
    }
    out.push_back(c);
  }
  return out;
}

std::vector<ClaimResult> evaluate_lemma2(const LyapunovTrace& trace, const ClaimContext& ctx) {
  std::vector<ClaimResult> out;
  const auto t = times(trace);
  for (int i = 0; i < 3; ++i) {
    const double eps_band = ctx.convergence_tolerance[i];
    const Lemma2Constants k = lemma2_for_X(ctx.manifold, ctx.solution.a[i], ctx.solution.X0[i]);
    std::vector<double> X;
    for (const auto& s : trace.samples) X.push_back(s.X[i]);
    const auto settled = settling_time_in_band(t, X, eps_band);
    // Where it applies: V_2i above the band and before X_i settles (once on the band, the
    // power law's right-hand side is below the integration error).
    double worst = -inf, t_worst = ctx.t0, checked = 0.0, failing = 0.0;
    for (std::size_t n = 0; n < trace.samples.size(); ++n) {
      const auto& s = trace.samples[n];
      if (std::abs(s.X[i]) < eps_band || (settled && s.t >= *settled)) continue;
      const double V2 = 0.5 * s.X[i] * s.X[i];   // eq. (38)
      const double dV2 = s.X[i] * s.Xdot[i];     // eq. (39)
      const double rhs = k.c * std::pow(V2, k.eps);
      const double excess = (dV2 + rhs) / rhs;   // > 0: eq. (12) fails at this sample
      const double w = sample_weight(t, n);
      checked += w;
      if (excess > VerifyTolerances::lemma2_relative) failing += w;
      if (excess > worst) {
        worst = excess;
        t_worst = s.t;
      }
    }
    ClaimResult c = claim(std::string("lemma2.V2.") + dof_names[i],
                          std::string("dV_2i/dt <= -c V_2i^eps for V_2i = X_") + dof_names[i] +
                              "^2 / 2, so X_i settles by V_2i(0)^{1-eps} / (c (1 - eps))",
                          "(12), (38)-(40)");
    c.inequality = "(dV_2i/dt + c V_2i^eps) / (c V_2i^eps) <= 1e-9 at every sample with |X_i| >= band before X_i "
                   "settles, and X_i settles by V_2i(0)^{1-eps} / (c (1 - eps))";
    c.measured = {{"max_relative_excess", worst == -inf ? 0.0 : worst},
                  {"time_checked", checked},
                  {"time_above_tolerance", failing},
                  {"time_into_band", settled ? *settled : std::numeric_limits<double>::quiet_NaN()}};
    c.bound = {{"c", k.c}, {"eps", k.eps}, {"settling_bound", k.settling_bound}};
    c.tolerance = "checked while |X_i| >= " + text(eps_band) + " and before X_i settles; relative excess <= " +
                  text(VerifyTolerances::lemma2_relative) + " is round-off (equality at t = 0)";
    c.margin_unit = std::string("relative");
    if (worst != -inf) {
      c.margin = -worst;
      c.time = t_worst;
    }
    // At t = 0 the two sides of (12) are equal by construction (c uses V_2i(0)), so round-off
    // decides the sign there.
    const bool inequality_exact = worst <= 0.0;
    const bool inequality_ok = worst <= VerifyTolerances::lemma2_relative;
    // A violation of the settling part has the settling's margin (the inequality's would say it
    // held), and none when X_i never settled: by how much it is late the run does not show.
    if (!settled) {
      c.verdict = ctx.t_end < k.settling_bound ? Verdict::not_reached : Verdict::violated;
      if (c.verdict == Verdict::violated) {
        c.note = "X_i did not settle although the run passed the Lemma 2 bound";
        c.margin = std::numeric_limits<double>::quiet_NaN();
        c.time.reset();
      }
    } else {
      const bool settling_ok = *settled <= k.settling_bound;
      c.verdict = !(inequality_ok && settling_ok) ? Verdict::violated
                  : inequality_exact                ? Verdict::holds
                                                    : Verdict::holds_within_tolerance;
      if (!settling_ok) {
        c.note = "X_i settled after the Lemma 2 bound";
        c.margin = k.settling_bound - *settled;
        c.margin_unit = std::string("s (the settling bound minus the time into the band)");
        c.time = *settled;
      }
    }
    if (!inequality_ok) {
      c.verdict = Verdict::violated;
      c.margin = -worst;  // the inequality's, which fails
      c.margin_unit = std::string("relative");
      c.time = t_worst;
      c.note = "eq. (12) fails on " + text(failing) + " s of the " + text(checked) +
               " s checked (eq. 40 assumes s = 0 exactly)";
    } else if (worst == -inf && verdict_holds(c.verdict)) {
      c.verdict = Verdict::not_exercised;
      c.note = "|X_i| was inside the band from the start: there was no decay for eq. (12) to bound";
    }
    out.push_back(c);
  }
  return out;
}

std::vector<ClaimResult> evaluate_theorem3(const LyapunovTrace& trace, const ClaimContext& ctx) {
  if (!ctx.adaptive || !trace.adaptive()) {
    ClaimResult c = claim("theorem3", "adaptive law: V3 of eq. (45) settles in finite time", "(42)-(52)");
    c.verdict = Verdict::not_applicable;
    c.note = "the controller has no adaptive estimate l_hat";
    return {c};
  }
  std::vector<ClaimResult> out;
  const auto t = times(trace);
  const double l = estimated_disturbance_bound(trace);
  const std::string l_note = "l is not known in closed form: estimated from this run as the largest ||dbar_l|| / H = " +
                             text(l) + " (eq. 11), " + text(estimated_disturbance_bound_without_saturation(trace)) +
                             " without what the actuator withholds (eq. 60)";
  const AdaptiveSeries a = adaptive_series(trace, ctx, l);

  ClaimResult premise = claim("theorem3.premise", "0 < varsigma l < 1, needed from eq. (48) to (49)", "(48), (49)");
  premise.inequality = "0 < varsigma l < 1";
  premise.measured = {{"varsigma_l", ctx.varsigma * l}, {"l_estimated", l}};
  premise.bound = {{"varsigma_l", 1.0}};
  premise.margin = std::min(ctx.varsigma * l, 1.0 - ctx.varsigma * l);  // to the nearer end: < 0 outside (0, 1)
  premise.verdict = ctx.varsigma * l > 0.0 && ctx.varsigma * l < 1.0 ? Verdict::holds : Verdict::violated;
  premise.note = l_note;
  out.push_back(premise);

  double worst = -inf, t_worst = ctx.t0, failing = 0.0, max_dV3 = -inf, t_max = ctx.t0, ups_min = inf, rising = 0.0;
  for (std::size_t k = 0; k < a.V3.size(); ++k) {
    const double excess = a.dV3[k] + a.Upsilon[k] * std::sqrt(a.V3[k]);  // eq. (52): must be <= 0
    if (excess > 0.0) failing += sample_weight(t, k);
    if (a.dV3[k] > 0.0) rising += sample_weight(t, k);
    if (excess > worst) {
      worst = excess;
      t_worst = t[k];
    }
    if (a.dV3[k] > max_dV3) {
      max_dV3 = a.dV3[k];
      t_max = t[k];
    }
    ups_min = std::min(ups_min, a.Upsilon[k]);
  }
  // eq. (50)-(52) assert Theta >= 0 and Lambda >= 0, hence Upsilon >= 0; s(0) = 0 makes Upsilon(0) = 0 up to round-off.
  double negative_time = 0.0, t_min = ctx.t0;
  for (std::size_t k = 0; k < a.Upsilon.size(); ++k) {
    if (a.Upsilon[k] < -VerifyTolerances::upsilon_round_off) negative_time += sample_weight(t, k);
    if (a.Upsilon[k] == ups_min) t_min = t[k];
  }
  ClaimResult pos = claim("theorem3.Upsilon_nonnegative", "Theta >= 0 and Lambda >= 0, so Upsilon >= 0", "(50)-(52)");
  pos.inequality = "min_t Upsilon(t) >= 0";
  pos.measured = {{"min_Upsilon", ups_min}, {"time_with_Upsilon_negative", negative_time}};
  pos.bound = {{"Upsilon", 0.0}};
  pos.margin = ups_min;
  pos.time = t_min;
  pos.tolerance = "Upsilon >= -" + text(VerifyTolerances::upsilon_round_off) + " (round-off)";
  pos.verdict = ups_min >= 0.0 ? Verdict::holds
                : ups_min >= -VerifyTolerances::upsilon_round_off ? Verdict::holds_within_tolerance
                                                                   : Verdict::violated;
  pos.note = l_note + (ctx.varsigma * l >= 1.0 ? "; varsigma l >= 1 makes Lambda negative" : "") +
             "; Theta < 0 where ||Mbar_n^{-1} dbar_l|| exceeds rho + ||M_n^{-1}|| l H";
  out.push_back(pos);

  ClaimResult ineq = claim("theorem3.V3_inequality", "dV3/dt <= -Upsilon V3^{1/2} along the run", "(45)-(52)");
  ineq.inequality = "dV3/dt + Upsilon V3^{1/2} <= 0 at every sample";
  ineq.measured = {{"max_dV3_dt_plus_Upsilon_sqrtV3", worst}, {"time_failing", failing}, {"max_dV3_dt", max_dV3},
                   {"time_of_max_dV3_dt", t_max}, {"min_Upsilon", ups_min}, {"time_with_dV3_dt_positive", rising}};
  ineq.bound = {{"dV3_dt_plus_Upsilon_sqrtV3", 0.0}};
  ineq.margin = -worst;
  ineq.time = t_worst;
  ineq.verdict = worst <= 0.0 ? Verdict::holds : Verdict::violated;
  ineq.note = l_note + "; Upsilon is evaluated per sample from eq. (50)";
  if (ineq.verdict == Verdict::holds && negative_time > 0.0) {
    // Where Upsilon < 0 the inequality is weaker than dV3/dt <= 0 and says nothing of the rate
    // Theorem 3 draws its settling time from: it held there only because Upsilon < 0.
    ineq.verdict = Verdict::holds_vacuously;
    ineq.note += "; Upsilon < 0 on " + text(negative_time) + " s of the " + text(ctx.t_end - ctx.t0) +
                 " s run, where the inequality is weaker than dV3/dt <= 0 and shows no convergence rate" +
                 (rising > 0.0 ? " (V3 grows on " + text(rising) + " s)" : std::string());
  }
  out.push_back(ineq);

  const double V3_0 = a.V3.empty() ? 0.0 : a.V3.front();
  const double ups0 = a.Upsilon.empty() ? 0.0 : a.Upsilon.front();
  const double T1_bound = ups0 > 0.0 ? 2.0 * std::sqrt(V3_0) / ups0 : inf;  // Lemma 2 with eps = 1/2
  const auto settled = settling_time_in_band(t, a.V3, VerifyTolerances::V3_relative * V3_0);
  ClaimResult st = claim("theorem3.settling", "V3 reaches 0 by T_1 <= 2 V3^{1/2}(0) / Upsilon", "(12), (52)");
  st.inequality = "the time V3 falls below 1e-6 V3(0) for good <= 2 V3^{1/2}(0) / Upsilon(0)";
  st.measured = {{"time_V3_settles", settled ? *settled : std::numeric_limits<double>::quiet_NaN()},
                 {"V3_0", V3_0}, {"V3_end", a.V3.empty() ? 0.0 : a.V3.back()}, {"Upsilon_0", ups0}};
  st.bound = {{"T1", T1_bound}};
  st.tolerance = "V3 < " + text(VerifyTolerances::V3_relative) + " V3(0) reads as 0";
  st.margin_unit = std::string("s");
  if (!std::isfinite(T1_bound)) {
    // An infinite bound holds whatever V3 does: the claim said nothing on this run.
    st.verdict = Verdict::holds_vacuously;
    if (settled) st.time = *settled;
  } else if (settled) {
    st.time = *settled;
    st.margin = T1_bound - *settled;
    st.verdict = *settled <= T1_bound ? Verdict::holds_within_tolerance : Verdict::violated;
  } else {
    st.verdict = ctx.t_end < T1_bound ? Verdict::not_reached : Verdict::violated;
  }
  st.note = l_note;
  if (!(ups0 > 0.0))
    st.note += "; Upsilon(0) = " + text(ups0) +
               ": Lambda of eq. (50) is proportional to |s| and s(0) = 0 (eq. 28), so the bound is infinite at t = 0 "
               "and no settling time can violate it";
  out.push_back(st);

  ClaimResult est = claim("theorem3.estimate_converges", "Delta l = l_hat - l converges to 0", "(43), (45), (52)");
  est.inequality = "|l_hat(t_end) - l| <= 0.01 l";
  const double lh_end = trace.samples.back().l_hat;
  est.measured = {{"l_hat_end", lh_end}, {"l_estimated", l}, {"relative_Delta_l_end", (lh_end - l) / l}};
  est.bound = {{"relative_Delta_l", 0.01}};
  est.tolerance = "|Delta l| <= 1% of l (l itself is estimated from the run)";
  est.margin = 0.01 - std::abs(lh_end - l) / l;
  est.verdict = std::abs(lh_end - l) <= 0.01 * l ? Verdict::holds_within_tolerance : Verdict::violated;
  est.note = l_note;
  out.push_back(est);
  return out;
}

std::vector<ClaimResult> evaluate_run_claims(const LyapunovTrace& trace, const ClaimContext& ctx) {
  std::vector<ClaimResult> all;
  for (auto part : {evaluate_theorem1(trace, ctx), evaluate_v1(trace, ctx), evaluate_disturbance_bound(trace, ctx),
                    evaluate_theorem2(trace, ctx), evaluate_lemma2(trace, ctx), evaluate_theorem3(trace, ctx)})
    all.insert(all.end(), part.begin(), part.end());
  if (!ctx.completed) {
    // A claim about the whole run cannot hold on a run the solver did not finish; what was
    // violated before the failure stays violated.
    for (auto& c : all) {
      if (!verdict_holds(c.verdict)) continue;
      c.verdict = Verdict::not_reached;
      c.note += std::string(c.note.empty() ? "" : "; ") + "the solver stopped at t = " + text(ctx.t_end) +
                " s: checked only up to there";
    }
  }
  return all;
}

}  // namespace usv
