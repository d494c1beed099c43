// FTSMC baseline of section 5.1: the integral manifold (57) and the law (58).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/controllers/reported_keys.hpp"
#include "usvtrack/controllers/ftsmc.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

Scenario scenario_with(std::vector<std::string> overrides = {}) {
  overrides.push_back("controller.name=ftsmc");
  return Scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini", overrides));
}

struct Probe {
  double t;
  Vec3 offset;    // eta - eta_d
  Vec3 nu;
  Vec3 integral;  // the controller's state
};

const std::vector<Probe> probes = {
    {0.4, {0.3, -0.2, 0.1}, {0.4, -0.1, 0.05}, {0.2, -0.5, 0.1}},
    {1.7, {-0.5, 0.8, -0.3}, {-0.2, 0.3, -0.4}, {-1.0, 0.7, 0.3}},
    {2.5, {0.05, 0.02, -0.04}, {0.9, 0.2, 0.3}, {0.0, 0.0, 0.0}},
    {6.0, {-0.02, -0.03, 0.02}, {0.1, -0.4, 0.2}, {0.3, 0.3, -0.2}},
};

struct Result {
  ControlInput in;
  Vec3 tau, s, integral_rate;
};

Result run_compute(const Scenario& sc, const Probe& p) {
  Result r;
  r.in.t = p.t;
  r.in.ref = sc.reference().at(p.t);
  r.in.eta = r.in.ref.position + p.offset;
  r.in.nu = p.nu;
  r.in.eta_dot = rotation(r.in.eta[2]) * r.in.nu;
  r.in.state = p.integral.data();
  double derivative[3] = {};
  ControlOutput out;
  out.state_derivative = derivative;
  sc.controller().compute(r.in, out);
  r.tau = out.tau;
  r.s = out.sliding;
  r.integral_rate = Vec3(derivative[0], derivative[1], derivative[2]);
  return r;
}

double sig_of(double x, double power) { return std::copysign(std::pow(std::abs(x), power), x); }

}  // namespace

TEST_CASE("FTSMC declares three states, the integral of eq. (57), which start at zero") {
  const Scenario sc = scenario_with();
  const Controller& c = sc.controller();
  REQUIRE(c.state_size() == 3);
  REQUIRE(c.state_names().size() == c.state_size());
  double state[3];
  for (double& x : state) x = std::numeric_limits<double>::quiet_NaN();
  c.initial_state(state);
  for (double x : state) CHECK(x == 0.0);
  CHECK(sc.loop().controller_state_count() == 3);
}

TEST_CASE("the integral state's derivative is xi1 sig^alpha1(eta_e) + xi2 sig^alpha2(omega_e) and s = omega_e + integral") {
  const Scenario sc = scenario_with({"ftsmc.xi1=15", "ftsmc.xi2=7", "ftsmc.alpha1=0.6"});
  const double alpha2 = 2.0 * 0.6 / 1.6;  // eq. (57)
  for (const Probe& p : probes) {
    const Result r = run_compute(sc, p);
    const Vec3 eta_e = r.in.eta - r.in.ref.position;
    const Vec3 omega_e = r.in.eta_dot - r.in.ref.velocity;
    for (int i = 0; i < 3; ++i) {
      CHECK(r.integral_rate[i] == Approx(15.0 * sig_of(eta_e[i], 0.6) + 7.0 * sig_of(omega_e[i], alpha2)).epsilon(1e-12));
      CHECK(r.s[i] == Approx(omega_e[i] + p.integral[i]).epsilon(1e-12));
    }
  }
}

TEST_CASE("the literal FTSMC law is J^T(eta) (-K1 s - K2 sig^mu(s) - beta sat(s)), eq. (58)") {
  const Scenario sc = scenario_with({"ftsmc.form=literal", "ftsmc.K1=20, 15, 8", "ftsmc.K2=10, 6, 3",
                                     "ftsmc.mu=0.7", "ftsmc.beta=2", "ftsmc.boundary_layer=0.05"});
  for (const Probe& p : probes) {
    const Result r = run_compute(sc, p);
    const Vec3 K1(20, 15, 8), K2(10, 6, 3);
    Vec3 bracket;
    for (int i = 0; i < 3; ++i) {
      const double sw = std::abs(r.s[i]) <= 0.05 ? r.s[i] / 0.05 : std::copysign(1.0, r.s[i]);
      bracket[i] = -K1[i] * r.s[i] - K2[i] * sig_of(r.s[i], 0.7) - 2.0 * sw;
    }
    const Vec3 expected = rotation(r.in.eta[2]).transpose() * bracket;
    CHECK((r.tau - expected).norm() <= 1e-12 * (1.0 + expected.norm()));
  }
}

TEST_CASE("FTSMC's mass-scaled and literal forms differ exactly by the nominal inertia M_n") {
  const Scenario scaled = scenario_with({"ftsmc.form=mass_scaled"});
  const Scenario literal = scenario_with({"ftsmc.form=literal"});
  for (const Probe& p : probes) {
    const Result a = run_compute(scaled, p);
    const Result b = run_compute(literal, p);
    const Mat3 M = scaled.nominal().at(p.t, p.nu).inertia;
    CHECK((a.tau - M * b.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
    CHECK((a.tau - b.tau).norm() > 1e-3 * a.tau.norm());  // the two forms are not the same law
  }
}

TEST_CASE("FTSMC's sign and sat switching agree while every |s_i| exceeds h, and differ inside the layer") {
  const Scenario with_sat = scenario_with({"ftsmc.switching=sat", "ftsmc.boundary_layer=0.01"});
  const Scenario with_sign = scenario_with({"ftsmc.switching=sign"});
  int compared = 0;
  for (const Probe& p : probes) {
    const Result a = run_compute(with_sat, p);
    const Result b = run_compute(with_sign, p);
    if (a.s.cwiseAbs().minCoeff() <= 0.01) continue;
    ++compared;
    CHECK((a.tau - b.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
  }
  REQUIRE(compared >= 2);

  // a state with s_x inside the boundary layer: the integral cancels omega_e up to 0.004
  Probe inside = probes[0];
  const ReferenceSample ref = with_sat.reference().at(inside.t);
  const Vec3 omega_e = rotation(ref.position[2] + inside.offset[2]) * inside.nu - ref.velocity;
  inside.integral = -omega_e + Vec3(0.004, 0.5, 0.5);
  const Result a = run_compute(with_sat, inside);
  const Result b = run_compute(with_sign, inside);
  REQUIRE(std::abs(a.s[0]) < 0.01);
  CHECK((a.tau - b.tau).norm() > 1e-3);
}

TEST_CASE("FTSMC's alpha1 outside (0, 1) is refused with an error naming the key") {
  for (const char* bad : {"ftsmc.alpha1=1", "ftsmc.alpha1=0", "ftsmc.alpha1=1.5"}) {
    try {
      scenario_with({bad});
      FAIL("accepted " << bad);
    } catch (const ConfigError& e) {
      CHECK(std::string(e.what()).find("ftsmc.alpha1") != std::string::npos);
    }
  }
}

TEST_CASE("mass-scaled FTSMC brings the section 5.1 errors below 1e-2 within 5 s and the literal form does not") {
  auto final_errors = [](const std::string& form) {
    const Scenario sc = scenario_with({"ftsmc.form=" + form});
    SimulationSpan span = sc.span();
    span.t_final = 5.0;
    const SimulationResult r = simulate(sc.loop(), sc.initial_state(), span, sc.solver_options());
    REQUIRE(r.completed);
    const Vec3 eta(r.y_final[0], r.y_final[1], r.y_final[2]);
    return Vec3((eta - sc.reference().at(5.0).position).cwiseAbs());
  };
  CHECK(final_errors("mass_scaled").maxCoeff() < 1e-2);
  CHECK(final_errors("literal").maxCoeff() > 5e-2);  // PAPER-NOTES note 5: the literal loop oscillates
}

TEST_CASE("FTSMC reports every resolved key of its section with the value it was given") {
  usv::testing::check_reported_keys("ftsmc", {"ftsmc.K1=19,18,17", "ftsmc.form=literal", "saturation.enabled=true", "ftsmc.anti_windup=clamp", "ftsmc.integral_limit=1,2,0.5"});
}
