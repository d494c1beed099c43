#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/studies/claims/claims.hpp"
#include "usvtrack/studies/claims/cross_run.hpp"

using namespace usv;

namespace {

const ClaimResult& find_claim(const std::vector<ClaimResult>& claims, const std::string& name) {
  for (const auto& c : claims)
    if (c.name == name) return c;
  FAIL("no claim named " << name);
  return claims.front();
}

// A synthetic adaptive trace: s_x and Delta l fall linearly to 0 at t_settle, with
// ||dbar_l|| = l H so that the run's estimate of l is exactly l.
LyapunovTrace synthetic_adaptive_trace(double l, double t_settle, double t_end, double s0 = 0.5) {
  LyapunovTrace tr;
  const double dt = 0.01, dl0 = 1.0;
  for (int k = 0; k * dt <= t_end + 1e-12; ++k) {
    LyapunovSample s;
    s.t = k * dt;
    const double f = std::max(0.0, 1.0 - s.t / t_settle);
    s.s = Vec3(s0 * f, 0.0, 0.0);
    s.s_dot = Vec3(s.t < t_settle ? -s0 / t_settle : 0.0, 0.0, 0.0);
    s.Xdot = Vec3::Ones();
    s.H = 2.0;
    s.Minv_norm = 0.1;
    s.d_l = Vec3(l * s.H, 0.0, 0.0);
    s.Minv_d_l = Vec3::Zero();
    s.l_hat = l - dl0 * f;
    s.l_hat_dot = s.t < t_settle ? dl0 / t_settle : 0.0;
    s.V1 = 0.5 * s.s.squaredNorm();
    s.dV1 = s.s.dot(s.s_dot);
    tr.samples.push_back(s);
  }
  return tr;
}

ClaimContext adaptive_context(double varsigma, double t_end) {
  ClaimContext ctx;
  ctx.adaptive = true;
  ctx.varsigma = varsigma;
  ctx.rho = 0.01;
  ctx.t_end = t_end;
  return ctx;
}

}  // namespace

TEST_CASE("the settling time in a band interpolates the last entry and is empty when the band is left at the end") {
  const std::vector<double> t{0, 1, 2, 3, 4};
  CHECK(*settling_time_in_band(t, {4, 3, 0.5, 0.1, 0.0}, 1.0) == Approx(1.0 + 2.0 / 2.5));
  CHECK(*settling_time_in_band(t, {0.1, 0.2, 0.1, 0.0, 0.0}, 1.0) == 0.0);
  CHECK_FALSE(settling_time_in_band(t, {0.1, 2.0, 0.1, 0.1, 3.0}, 1.0));
  // re-entry counts from the last exit
  CHECK(*settling_time_in_band(t, {2, 0.5, 2, 0.0, 0.0}, 1.0) == Approx(2.5));
}

TEST_CASE("Lemma 2's bound on V_2i of eq. (40) is |X0|^gamma e^{(b/alpha)|X0|^gamma} / (gamma a^{1/alpha}), above T_0") {
  ManifoldParameters p;
  for (double X0 : {0.01, 0.3, 2.0, 7.0})
    for (double a : {0.5, 2.8640, 12.3}) {
      const Lemma2Constants k = lemma2_for_X(p, a, X0);
      const double g = p.gamma(), u = std::pow(X0, g);
      CHECK(k.settling_bound == Approx(u * std::exp(p.b / p.alpha * u) / (g * std::pow(a, 1.0 / p.alpha))));
      CHECK(k.settling_bound >= PredefinedTimeManifold::settling_time(p, a, X0));
      CHECK(k.eps == Approx((p.alpha + 1.0) / (2.0 * p.alpha)));
    }
}

TEST_CASE("Theorem 3's premise varsigma l < 1 is judged on the l estimated from the trace") {
  const LyapunovTrace tr = synthetic_adaptive_trace(1.5, 2.0, 5.0);
  REQUIRE(estimated_disturbance_bound(tr) == Approx(1.5));
  const auto ok = evaluate_theorem3(tr, adaptive_context(0.5, 5.0));
  CHECK(find_claim(ok, "theorem3.premise").verdict == Verdict::holds);
  CHECK(find_claim(ok, "theorem3.premise").margin == Approx(0.25));
  const auto bad = evaluate_theorem3(tr, adaptive_context(1.0, 5.0));
  CHECK(find_claim(bad, "theorem3.premise").verdict == Verdict::violated);
  CHECK(find_claim(bad, "theorem3.premise").margin == Approx(-0.5));
  CHECK(find_claim(bad, "theorem3.Upsilon_nonnegative").verdict == Verdict::violated);  // 1 - varsigma l < 0
}

TEST_CASE("Theorem 3's settling claim holds when V3 settles before 2 V3^{1/2}(0) / Upsilon(0) and fails after") {
  const double l = 1.5, varsigma = 0.5;
  // Upsilon(0) from eq. (50)-(52) for the synthetic values
  const double alpha = ManifoldParameters{}.alpha;
  const double theta = alpha * (0.01 + 0.1 * l * 2.0);
  const double lambda = alpha * (1.0 - l * varsigma) * 0.5 * 0.1 * 2.0;
  const double ups0 = std::min(std::sqrt(2.0) * theta, std::sqrt(2.0) / std::sqrt(alpha * l) * lambda);
  const double V30 = 0.5 * 0.25 + 0.5 * alpha * l * 1.0;
  const double T1 = 2.0 * std::sqrt(V30) / ups0;

  const auto fast = evaluate_theorem3(synthetic_adaptive_trace(l, 0.5 * T1, 2.0 * T1), adaptive_context(varsigma, 2.0 * T1));
  const auto& f = find_claim(fast, "theorem3.settling");
  CHECK(f.bound[0].second == Approx(T1));
  CHECK(f.verdict == Verdict::holds_within_tolerance);
  CHECK(f.margin > 0.0);

  const auto slow = evaluate_theorem3(synthetic_adaptive_trace(l, 1.5 * T1, 2.0 * T1), adaptive_context(varsigma, 2.0 * T1));
  CHECK(find_claim(slow, "theorem3.settling").verdict == Verdict::violated);
  CHECK(find_claim(slow, "theorem3.settling").margin < 0.0);

  const auto cut = evaluate_theorem3(synthetic_adaptive_trace(l, 1.5 * T1, 0.8 * T1), adaptive_context(varsigma, 0.8 * T1));
  CHECK(find_claim(cut, "theorem3.settling").verdict == Verdict::not_reached);
}

TEST_CASE("Theorem 3 does not apply to a law without the adaptive estimate") {
  LyapunovTrace tr;
  tr.samples.push_back(LyapunovSample{});
  const auto c = evaluate_theorem3(tr, ClaimContext{});
  REQUIRE(c.size() == 1);
  CHECK(c[0].verdict == Verdict::not_applicable);
}

TEST_CASE("the predefined-time property across runs fails for a run slower than its T and is not reached for a short one") {
  auto run = [](std::string folder, std::optional<double> conv, double T, double duration,
                std::optional<bool> within = std::nullopt) {
    RunSummary r;
    r.folder = std::move(folder);
    r.convergence_time_overall = conv;
    r.predefined_time = T;
    r.duration = duration;
    r.converged_within_T = conv ? std::optional<bool>(*conv <= T) : within;
    return r;
  };
  const std::vector<RunSummary> good{run("a", 0.9, 1.0, 5.0), run("b", 2.5, 3.0, 5.0)};
  const ClaimResult g = evaluate_predefined_time_property(good);
  CHECK(g.verdict == Verdict::holds_within_tolerance);
  CHECK(g.margin == Approx(0.1));

  auto bad = good;
  bad.push_back(run("c", 1.2, 1.0, 5.0));
  const ClaimResult b = evaluate_predefined_time_property(bad);
  CHECK(b.verdict == Verdict::violated);
  CHECK(b.margin == Approx(-0.2));
  CHECK(b.note.find("c (") != std::string::npos);

  auto unconverged = good;
  unconverged.push_back(run("d", std::nullopt, 1.0, 10.0, false));  // outside its band after T
  CHECK(evaluate_predefined_time_property(unconverged).verdict == Verdict::violated);

  auto short_run = good;
  short_run.push_back(run("e", std::nullopt, 1.0, 0.5));
  CHECK(evaluate_predefined_time_property(short_run).verdict == Verdict::not_reached);

  // Inside its bands from before T on, but the run ends before the hold time has passed: censored,
  // and whether it settled within T cannot be told.
  auto censored = good;
  censored.push_back(run("f", std::nullopt, 1.0, 1.5));
  CHECK(evaluate_predefined_time_property(censored).verdict == Verdict::not_reached);
}

TEST_CASE("the V3 inequality holds vacuously where Upsilon < 0, and an infinite settling bound holds vacuously") {
  // varsigma l = 1.5 > 1 makes Lambda, hence Upsilon, negative while s != 0; V3 still falls, so
  // dV3/dt + Upsilon V3^{1/2} <= 0 holds, but only in a form weaker than dV3/dt <= 0.
  const auto weak = evaluate_theorem3(synthetic_adaptive_trace(1.5, 2.0, 5.0), adaptive_context(1.0, 5.0));
  const auto& w = find_claim(weak, "theorem3.V3_inequality");
  CHECK(w.verdict == Verdict::holds_vacuously);
  CHECK_THAT(w.note, Catch::Contains("Upsilon < 0"));
  const auto strong = evaluate_theorem3(synthetic_adaptive_trace(1.5, 2.0, 5.0), adaptive_context(0.5, 5.0));
  CHECK(find_claim(strong, "theorem3.V3_inequality").verdict == Verdict::holds);
  // s(0) = 0: Lambda(0) = 0, Upsilon(0) = 0 and the bound 2 V3^{1/2}(0) / Upsilon(0) is infinite.
  const auto from_zero = evaluate_theorem3(synthetic_adaptive_trace(1.5, 2.0, 5.0, 0.0), adaptive_context(0.5, 5.0));
  const auto& st = find_claim(from_zero, "theorem3.settling");
  CHECK(st.verdict == Verdict::holds_vacuously);
  CHECK(std::isinf(st.bound[0].second));
  CHECK(verdict_holds(st.verdict));
  CHECK_FALSE(verdict_holds(Verdict::not_exercised));
}
