// Adaptive PT-NTSMC, section 4.2: eqs. (42)-(44) on the section 5.1 scenario.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/controllers/reported_keys.hpp"
#include "usvtrack/controllers/adaptive_pt_ntsmc.hpp"
#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

Scenario scenario_with(const std::string& controller, std::vector<std::string> overrides = {}) {
  overrides.push_back("controller.name=" + controller);
  return Scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini", overrides));
}

// A measured state away from the reference, so that s, X_dot and the switching are all nonzero.
struct Probe {
  double t;
  Vec3 offset;  // eta - eta_d
  Vec3 nu;
};

const std::vector<Probe> probes = {
    {0.4, {0.3, -0.2, 0.1}, {0.4, -0.1, 0.05}},
    {1.7, {-0.5, 0.8, -0.3}, {-0.2, 0.3, -0.4}},
    {2.5, {0.05, 0.02, -0.04}, {0.9, 0.2, 0.3}},
    {6.0, {-0.02, -0.03, 0.02}, {0.1, -0.4, 0.2}},
};

ControlInput input_for(const Scenario& sc, const Probe& p, const double* state) {
  ControlInput in;
  in.t = p.t;
  in.ref = sc.reference().at(p.t);
  in.eta = in.ref.position + p.offset;
  in.nu = p.nu;
  in.eta_dot = rotation(in.eta[2]) * in.nu;
  in.state = state;
  return in;
}

struct Result {
  Vec3 tau, s;
  double l_hat_dot = 0.0;
  std::vector<double> signals;
};

Result run_compute(const Controller& c, const ControlInput& in) {
  Result r;
  double derivative[8] = {};
  r.signals.assign(c.signal_names().size(), 0.0);
  ControlOutput out;
  out.state_derivative = derivative;
  out.signals = r.signals.data();
  c.compute(in, out);
  r.tau = out.tau;
  r.s = out.sliding;
  r.l_hat_dot = derivative[0];
  return r;
}

double spectral_norm_of_inverse(const Mat3& m) {
  Eigen::JacobiSVD<Mat3> svd(m);
  return 1.0 / svd.singularValues().minCoeff();
}

struct LhatRecorder : SimulationObserver {
  explicit LhatRecorder(const ClosedLoop& loop) : controller_state(loop.layout().block(loop_state::controller_state)) {}
  const StateBlock& controller_state;
  std::vector<double> l_hat;
  void on_sample(double, const double* y) override { l_hat.push_back(controller_state.in(y)[0]); }
};

}  // namespace

TEST_CASE("the adaptive PT-NTSMC declares one state, l_hat, which starts at l_hat(0)") {
  const Scenario sc = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.l_hat0=2.5"});
  const Controller& c = sc.controller();
  REQUIRE(c.state_size() == 1);
  REQUIRE(c.state_names().size() == c.state_size());
  CHECK(c.state_names()[0] == "l_hat");
  double state = std::numeric_limits<double>::quiet_NaN();
  c.initial_state(&state);
  CHECK(state == 2.5);
  CHECK(sc.loop().controller_state_count() == 1);
}

TEST_CASE("l_hat's derivative is eq. (43) and D1_hat is eq. (42)") {
  const Scenario sc = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.varsigma=0.7"});
  const auto& c = dynamic_cast<const AdaptivePtNtsmc&>(sc.controller());
  const double alpha = 27.0 / 19.0, l_hat = 3.2;
  for (const Probe& p : probes) {
    const ControlInput in = input_for(sc, p, &l_hat);
    const Result r = run_compute(c, in);
    const ManifoldSample m = c.manifold().evaluate(in.t, in.eta - in.ref.position, in.eta_dot - in.ref.velocity);
    const double v = in.eta_dot.norm();
    const double H = 1.0 + v + v * v;
    const double inv_norm = spectral_norm_of_inverse(sc.nominal().at(in.t, in.nu).inertia);
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += std::abs(m.s[i]) * std::pow(std::abs(m.Xdot[i]), alpha - 1.0);
    CHECK(r.l_hat_dot == Approx(0.7 * inv_norm * sum * H).epsilon(1e-12));
    CHECK(r.signals.back() == Approx(inv_norm * l_hat * H).epsilon(1e-12));
    CHECK((r.s - m.s).norm() == 0.0);
  }
}

TEST_CASE("l_hat never decreases: its derivative is non-negative and it rises along a closed-loop run") {
  const Scenario sc = scenario_with("adaptive-pt-ntsmc");
  for (const Probe& p : probes)
    for (double sign_flip : {1.0, -1.0}) {
      Probe q = p;
      q.offset *= sign_flip;
      q.nu *= sign_flip;
      const double l_hat = 1.0;
      CHECK(run_compute(sc.controller(), input_for(sc, q, &l_hat)).l_hat_dot >= 0.0);
    }

  SimulationSpan span = sc.span();
  span.t_final = 3.0;
  span.output_interval = 0.01;
  LhatRecorder rec(sc.loop());
  const SimulationResult result = simulate(sc.loop(), sc.initial_state(), span, sc.solver_options(), &rec);
  REQUIRE(result.completed);
  REQUIRE(rec.l_hat.size() > 100);
  for (std::size_t k = 1; k < rec.l_hat.size(); ++k) REQUIRE(rec.l_hat[k] >= rec.l_hat[k - 1]);
  CHECK(rec.l_hat.back() > rec.l_hat.front() + 1e-3);  // it does adapt
}

TEST_CASE("with varsigma = 0 and L_0 = 0 the adaptive law is PT-NTSMC with l = l_hat(0)") {
  const Scenario adaptive = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.varsigma=0", "adaptive-pt-ntsmc.L0=0",
                                                               "adaptive-pt-ntsmc.l_hat0=20",
                                                               "adaptive-pt-ntsmc.predefined_time=1"});
  const Scenario fixed = scenario_with("pt-ntsmc", {"pt-ntsmc.disturbance_bound_l=20"});
  double l_hat = 0.0;
  adaptive.controller().initial_state(&l_hat);
  for (const Probe& p : probes) {
    const Result a = run_compute(adaptive.controller(), input_for(adaptive, p, &l_hat));
    const Result f = run_compute(fixed.controller(), input_for(fixed, p, nullptr));
    CHECK(a.l_hat_dot == 0.0);
    CHECK((a.s - f.s).norm() <= 1e-12 * (1.0 + f.s.norm()));
    CHECK((a.tau - f.tau).norm() <= 1e-12 * (1.0 + f.tau.norm()));
  }
  // and so is the whole closed loop
  SimulationSpan span = adaptive.span();
  span.t_final = 2.0;
  const SimulationResult ra = simulate(adaptive.loop(), adaptive.initial_state(), span, adaptive.solver_options());
  const SimulationResult rf = simulate(fixed.loop(), fixed.initial_state(), span, fixed.solver_options());
  REQUIRE(ra.completed);
  REQUIRE(rf.completed);
  const Vec3 iae_adaptive = adaptive.loop().layout().block(loop_state::iae).vec3(ra.y_final.data());
  const Vec3 iae_fixed = fixed.loop().layout().block(loop_state::iae).vec3(rf.y_final.data());
  for (int i = 0; i < 3; ++i) CHECK(iae_adaptive[i] == Approx(iae_fixed[i]).epsilon(1e-6));
}

TEST_CASE("eq. (44): L_0 adds -R^T M_n L_0 s and l_hat adds -R^T M_n ||M_n^-1|| l_hat H sw(s)") {
  const Scenario with_L0 = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.L0=7"});
  const Scenario without = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.L0=0"});
  for (const Probe& p : probes) {
    const double l1 = 1.5, l2 = 4.0;
    const ControlInput in1 = input_for(with_L0, p, &l1);
    const Result a = run_compute(with_L0.controller(), in1);
    const Result b = run_compute(without.controller(), input_for(without, p, &l1));
    const Result c = run_compute(with_L0.controller(), input_for(with_L0, p, &l2));
    const Mat3 M = with_L0.nominal().at(in1.t, in1.nu).inertia;
    const Mat3 Rt = rotation(in1.eta[2]).transpose();
    const Vec3 expected_L0 = -M * (Rt * (7.0 * a.s));
    CHECK((a.tau - b.tau - expected_L0).norm() <= 1e-9 * (1.0 + expected_L0.norm()));
    const double v = in1.eta_dot.norm();
    const Vec3 expected_l = -M * (Rt * (spectral_norm_of_inverse(M) * (l2 - l1) * (1.0 + v + v * v) * sat(a.s, 0.01)));
    CHECK((c.tau - a.tau - expected_l).norm() <= 1e-9 * (1.0 + expected_l.norm()));
  }
}

TEST_CASE("the adaptive law's sign and sat switching agree while every |s_i| exceeds h") {
  const Scenario with_sat = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.switching=sat"});
  const Scenario with_sign = scenario_with("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.switching=sign"});
  const double h = 0.01, l_hat = 2.0;
  int compared = 0;
  for (const Probe& p : probes) {
    const Result a = run_compute(with_sat.controller(), input_for(with_sat, p, &l_hat));
    const Result b = run_compute(with_sign.controller(), input_for(with_sign, p, &l_hat));
    if (a.s.cwiseAbs().minCoeff() <= h) continue;
    ++compared;
    CHECK((a.tau - b.tau).norm() <= 1e-12 * (1.0 + a.tau.norm()));
  }
  REQUIRE(compared >= 2);
}

TEST_CASE("adaptive PT-NTSMC reports every resolved key of its section with the value it was given") {
  usv::testing::check_reported_keys("adaptive-pt-ntsmc", {"adaptive-pt-ntsmc.predefined_time=2", "adaptive-pt-ntsmc.L0=15", "saturation.enabled=true", "adaptive-pt-ntsmc.adaptation_when_saturated=freeze"});
}
