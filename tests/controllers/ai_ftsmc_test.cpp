// AI-FTSMC baseline of section 5.1: the manifold (57), the law (59) and its b_hat adaptation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/controllers/reported_keys.hpp"
#include "usvtrack/controllers/ai_ftsmc.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

Scenario scenario_with(const std::string& controller, std::vector<std::string> overrides = {}) {
  overrides.push_back("controller.name=" + controller);
  return Scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini", overrides));
}

struct Probe {
  double t;
  Vec3 offset;  // eta - eta_d
  Vec3 nu;
  Vec3 integral;
  double b_hat;
};

const std::vector<Probe> probes = {
    {0.4, {0.3, -0.2, 0.1}, {0.4, -0.1, 0.05}, {0.2, -0.5, 0.1}, 0.3},
    {1.7, {-0.5, 0.8, -0.3}, {-0.2, 0.3, -0.4}, {-1.0, 0.7, 0.3}, 2.0},
    {2.5, {0.05, 0.02, -0.04}, {0.9, 0.2, 0.3}, {0.0, 0.0, 0.0}, 0.01},
    {6.0, {-0.02, -0.03, 0.02}, {0.1, -0.4, 0.2}, {0.3, 0.3, -0.2}, 5.0},
};

struct Result {
  ControlInput in;
  Vec3 tau, s, integral_rate;
  double b_hat_dot = 0.0;
};

// Runs compute() of the scenario's controller; AI-FTSMC gets [integral, b_hat], FTSMC [integral].
Result run_compute(const Scenario& sc, const Probe& p) {
  Result r;
  r.in.t = p.t;
  r.in.ref = sc.reference().at(p.t);
  r.in.eta = r.in.ref.position + p.offset;
  r.in.nu = p.nu;
  r.in.eta_dot = rotation(r.in.eta[2]) * r.in.nu;
  const double state[4] = {p.integral[0], p.integral[1], p.integral[2], p.b_hat};
  r.in.state = state;
  double derivative[4] = {};
  ControlOutput out;
  out.state_derivative = derivative;
  sc.controller().compute(r.in, out);
  r.in.state = nullptr;
  r.tau = out.tau;
  r.s = out.sliding;
  r.integral_rate = Vec3(derivative[0], derivative[1], derivative[2]);
  r.b_hat_dot = derivative[3];
  return r;
}

double G_of(const Vec3& eta_dot) {
  const double v = eta_dot.norm(), alpha2 = 2.0 * 0.9 / 1.9;
  return 1.0 + v + v * v + v * v * v + std::pow(v, alpha2);
}

}  // namespace

TEST_CASE("AI-FTSMC declares four states, the integral of eq. (57) and b_hat, which start at 0 and b_hat(0)") {
  const Scenario sc = scenario_with("ai-ftsmc", {"ai-ftsmc.b_hat0=0.7"});
  const Controller& c = sc.controller();
  REQUIRE(c.state_size() == 4);
  REQUIRE(c.state_names().size() == c.state_size());
  CHECK(c.state_names()[3] == "b_hat");
  double state[4];
  for (double& x : state) x = std::numeric_limits<double>::quiet_NaN();
  c.initial_state(state);
  CHECK(state[0] == 0.0);
  CHECK(state[1] == 0.0);
  CHECK(state[2] == 0.0);
  CHECK(state[3] == 0.7);
  CHECK(sc.loop().controller_state_count() == 4);
}

TEST_CASE("G under eq. (59) is 1 + |v| + |v|^2 + |v|^3 + |v|^alpha2 of the earth-frame speed") {
  CHECK(adaptive_gain_growth(Vec3(0.3, 0.4, 0.0), 2.0 * 0.9 / 1.9) ==
        Approx(1.0 + 0.5 + 0.25 + 0.125 + std::pow(0.5, 1.8 / 1.9)).epsilon(1e-14));
  CHECK(adaptive_gain_growth(Vec3::Zero(), 0.9) == 1.0);
}

TEST_CASE("b_hat's derivative is -zeta1 b_hat + zeta2 ||s||^2 G / (||s|| + gamma) with gamma = phi / (1 + G)") {
  const Scenario sc = scenario_with("ai-ftsmc", {"ai-ftsmc.zeta1=3", "ai-ftsmc.zeta2=0.2", "ai-ftsmc.phi=0.4"});
  for (const Probe& p : probes) {
    const Result r = run_compute(sc, p);
    const double G = G_of(r.in.eta_dot), gamma = 0.4 / (1.0 + G), ns = r.s.norm();
    CHECK(r.b_hat_dot == Approx(-3.0 * p.b_hat + 0.2 * ns * ns * G / (ns + gamma)).epsilon(1e-12));
    // the manifold is eq. (57)'s, as for FTSMC
    const Vec3 omega_e = r.in.eta_dot - r.in.ref.velocity;
    CHECK((r.s - (omega_e + p.integral)).norm() <= 1e-12);
  }
}

TEST_CASE("the literal AI-FTSMC law is J^T(eta) (-K1 s - K2 sig^mu(s) - b_hat G s / (||s|| + gamma)), eq. (59)") {
  const Scenario sc = scenario_with("ai-ftsmc", {"ai-ftsmc.form=literal", "ai-ftsmc.phi=0.3"});
  for (const Probe& p : probes) {
    const Result r = run_compute(sc, p);
    const double G = G_of(r.in.eta_dot), gamma = 0.3 / (1.0 + G);
    Vec3 bracket;
    for (int i = 0; i < 3; ++i)
      bracket[i] = -20.0 * r.s[i] - 10.0 * std::copysign(std::pow(std::abs(r.s[i]), 0.9), r.s[i]) -
                   p.b_hat * G * r.s[i] / (r.s.norm() + gamma);
    const Vec3 expected = rotation(r.in.eta[2]).transpose() * bracket;
    CHECK((r.tau - expected).norm() <= 1e-12 * (1.0 + expected.norm()));
  }
}

TEST_CASE("AI-FTSMC's mass-scaled and literal forms differ exactly by the nominal inertia M_n") {
  const Scenario scaled = scenario_with("ai-ftsmc", {"ai-ftsmc.form=mass_scaled"});
  const Scenario literal = scenario_with("ai-ftsmc", {"ai-ftsmc.form=literal"});
  for (const Probe& p : probes) {
    const Result a = run_compute(scaled, p);
    const Result b = run_compute(literal, p);
    const Mat3 M = scaled.nominal().at(p.t, p.nu).inertia;
    CHECK((a.tau - M * b.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
    CHECK(a.b_hat_dot == b.b_hat_dot);  // the form changes only the output map
  }
}

TEST_CASE("with b_hat = 0 AI-FTSMC commands what FTSMC with beta = 0 commands") {
  const Scenario ai = scenario_with("ai-ftsmc");
  const Scenario ft = scenario_with("ftsmc", {"ftsmc.beta=0"});
  for (Probe p : probes) {
    p.b_hat = 0.0;
    const Result a = run_compute(ai, p);
    const Result f = run_compute(ft, p);
    CHECK((a.tau - f.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
    CHECK((a.integral_rate - f.integral_rate).norm() <= 1e-12 * (1.0 + a.integral_rate.norm()));
  }
}

TEST_CASE("AI-FTSMC's sign and sat switching agree while every |s_i| exceeds h") {
  const Scenario with_sat = scenario_with("ai-ftsmc", {"ai-ftsmc.switching=sat", "ai-ftsmc.boundary_layer=0.01"});
  const Scenario with_sign = scenario_with("ai-ftsmc", {"ai-ftsmc.switching=sign"});
  const Scenario smooth = scenario_with("ai-ftsmc", {"ai-ftsmc.switching=smooth"});
  int compared = 0;
  for (const Probe& p : probes) {
    const Result a = run_compute(with_sat, p);
    const Result b = run_compute(with_sign, p);
    if (a.s.cwiseAbs().minCoeff() <= 0.01) continue;
    ++compared;
    CHECK((a.tau - b.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
    // eq. (59)'s own s / (||s|| + gamma) is a different switching: it differs whenever b_hat > 0
    CHECK((run_compute(smooth, p).tau - a.tau).norm() > 1e-6);
  }
  REQUIRE(compared >= 2);
}

TEST_CASE("mass-scaled AI-FTSMC reproduces Table 2's IAE on section 5.1 within 1%") {
  const Scenario sc = scenario_with("ai-ftsmc", {"output.timeseries=false"});
  const RunRecord run = execute_run(sc);
  REQUIRE(run.status == RunStatus::completed);
  const Vec3 table2(0.5402, 0.9785, 0.2748);  // Table 2, AI-FTSMC: x, y, psi
  for (int i = 0; i < 3; ++i) CHECK(run.metrics.iae[i] == Approx(table2[i]).epsilon(0.01));
}

TEST_CASE("AI-FTSMC reports every resolved key of its section with the value it was given") {
  usv::testing::check_reported_keys("ai-ftsmc", {"ai-ftsmc.switching=sat", "ai-ftsmc.boundary_layer=0.02", "saturation.enabled=true", "ai-ftsmc.anti_windup=back_calculation", "ai-ftsmc.anti_windup_gain=2"});
}
