// Anti-windup of integral states and adaptive estimates under input saturation (controllers/anti_windup.hpp),
// as the section 5.1 baselines and adaptive PT-NTSMC use it.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/controllers/ftsmc.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/models/input_saturation.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";
const std::string paper52 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";

AntiWindupParameters scheme(AntiWindupScheme s) {
  AntiWindupParameters p;
  p.scheme = s;
  return p;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every number a run integrates, bit for bit: the metrics and the final state.
std::vector<std::uint64_t> fingerprint(const RunRecord& r) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < 3; ++i) {
    out.push_back(bits(r.metrics.iae[i]));
    out.push_back(bits(r.metrics.itae[i]));
    out.push_back(bits(r.metrics.control_energy[i]));
  }
  for (double y : r.simulation.y_final) out.push_back(bits(y));
  out.push_back(static_cast<std::uint64_t>(r.simulation.stats.steps));
  return out;
}

RunRecord run(const std::string& config, std::vector<std::string> overrides) {
  overrides.push_back("output.timeseries=false");
  const Scenario scenario(load_scenario_values(config, overrides));
  const RunRecord r = execute_run(scenario);
  REQUIRE(r.status == RunStatus::completed);
  return r;
}

}  // namespace

TEST_CASE("conditional integration freezes the entry the saturated axes act on most and leaves a helping rate alone") {
  const AntiWindupParameters p = scheme(AntiWindupScheme::conditional);
  const Vec3 state(0.1, 0.2, 0.3), rate(2.0, -1.0, 0.5);
  // The saturated axes' deficit maps to dx = (-4, -1, 0): x_dot = 2 drives x away from it.
  const Vec3 correction(-4.0, -1.0, 0.0);
  const Vec3 deep = integral_rate(p, state, rate, correction, correction, 1.0);
  CHECK(deep[0] == 0.0);                    // frozen outright
  CHECK(deep[1] == -1.0);                   // y_dot = -1 goes the way of dx_y: it reduces the mismatch
  CHECK(deep[2] == 0.5);                    // not acted on
  const Vec3 opposed = integral_rate(p, state, Vec3(2.0, 1.0, 0.5), correction, correction, 1.0);
  CHECK(opposed[1] == Approx(1.0 * (1.0 - 0.25)));  // kappa_y = 1/4 of the largest
  const Vec3 half = integral_rate(p, state, rate, correction, correction, 0.5);
  CHECK(half[0] == Approx(1.0));            // half-way into the band: half the rate
  CHECK(integral_rate(p, state, rate, correction, Vec3::Zero(), 0.0) == rate);  // nothing saturated
}

TEST_CASE("back-calculation adds k_b times the correction and with k_b = 0 is the law as written") {
  AntiWindupParameters p = scheme(AntiWindupScheme::back_calculation);
  p.gain = 3.0;
  const Vec3 rate(1, 2, 3), correction(0.5, -1, 0);
  CHECK(integral_rate(p, Vec3::Zero(), rate, correction, correction, 1.0) == Vec3(2.5, -1.0, 3.0));
  p.gain = 0.0;
  CHECK(integral_rate(p, Vec3::Zero(), rate, correction, correction, 1.0) == rate);
}

TEST_CASE("the clamp stops the integral at its limit only when the rate points outward and the law reads it clamped") {
  AntiWindupParameters p = scheme(AntiWindupScheme::clamp);
  p.integral_limit = Vec3(1, 1, 0.5);
  const Vec3 state(1.0, -1.2, 0.1);
  const Vec3 r = integral_rate(p, state, Vec3(0.3, 0.2, -4.0), Vec3::Zero(), Vec3::Zero(), 0.0);
  CHECK(r == Vec3(0.0, 0.2, -4.0));
  CHECK(integral_rate(p, state, Vec3(-0.3, -0.2, 1.0), Vec3::Zero(), Vec3::Zero(), 0.0) == Vec3(-0.3, 0.0, 1.0));
  CHECK(effective_integral(p, state) == Vec3(1.0, -1.0, 0.1));
  CHECK(effective_integral(scheme(AntiWindupScheme::none), state) == state);
}

TEST_CASE("the depth of saturation rises from 0 at c tau_lim to 1 at (c + w) tau_lim, and is 0 without a limit") {
  const InputSaturation clip(SaturationShape::clip, Vec3(50, 50, 30));
  const ActuatorView view(clip, nullptr);
  AntiWindupParameters p;
  p.saturation_threshold = 1.0;
  p.saturation_band = 0.1;
  const Vec3 d = saturation_depth(p, view, Vec3(50.0, -52.5, 100.0));
  CHECK(d[0] == 0.0);
  CHECK(d[1] == Approx(0.5));
  CHECK(d[2] == 1.0);
  p.saturation_band = 0.0;
  CHECK(saturation_depth(p, view, Vec3(50.001, 0, 0))[0] == 1.0);
  CHECK(saturation_depth(p, ActuatorView::ideal(), Vec3(1e9, 1e9, 1e9)) == Vec3::Zero());
  CHECK(estimate_rate(p, 2.0, 1.0) == 2.0);  // continue: as written
  p.estimate = EstimateUnderSaturation::freeze;
  CHECK(estimate_rate(p, 2.0, 1.0) == 0.0);
  CHECK(estimate_rate(p, 2.0, 0.25) == 1.5);
  CHECK(estimate_rate(p, -2.0, 1.0) == -2.0);  // a decreasing estimate may still decrease
}

TEST_CASE("FTSMC with conditional integration keeps a saturated axis's integral constant while it would wind up") {
  // psi = 0 (heading north), the velocity error zero and the x integral at -3 m/s: s = (-3, 0, 0),
  // so only surge is commanded, far beyond 50 N, and its deficit acts on the x integral alone.
  const Scenario sc(load_scenario_values(
      paper52, {"controller.name=ftsmc", "ftsmc.anti_windup=conditional", "saturation.model=clip"}));
  const InputSaturation clip(SaturationShape::clip, Vec3(50, 50, 30));
  double state[3] = {-3.0, 0.0, 0.0};
  ControlInput in;
  in.t = 0.5;
  in.ref = sc.reference().at(in.t);
  in.eta = Vec3(in.ref.position[0] - 3.0, in.ref.position[1], 0.0);  // 3 m behind in x
  in.nu = in.ref.velocity;  // R(0) = I: eta_dot = eta_d_dot
  in.eta_dot = in.ref.velocity;
  in.state = state;
  const ActuatorView view(clip, nullptr);
  in.actuator = &view;
  double rate[3];
  ControlOutput out;
  out.state_derivative = rate;
  sc.controller().compute(in, out);
  REQUIRE(std::abs(out.tau[0]) > 55.0);  // deep in saturation
  REQUIRE(std::abs(out.tau[1]) < 1e-9);
  REQUIRE(std::abs(out.tau[2]) < 1e-9);
  const Vec3 integrand = SlidingIntegralManifold({}).integrand(in.eta - in.ref.position, in.eta_dot - in.ref.velocity);
  CHECK(rate[0] == 0.0);  // the x integral is held
  CHECK(integrand[0] < 0.0);  // as written it would grow more negative, commanding still more surge
  CHECK(rate[1] == integrand[1]);
  CHECK(rate[2] == integrand[2]);
  // The same state with ideal actuators integrates as written.
  in.actuator = nullptr;
  sc.controller().compute(in, out);
  CHECK(rate[0] == integrand[0]);
  CHECK(rate[1] == integrand[1]);
}

TEST_CASE("without saturation every anti-windup scheme gives the as-written run bit for bit") {
  // Section 5.1 has no saturation. The clamp bounds the integral whether or not the actuators
  // saturate, so its limit is set above what the integral reaches there (below 3 m/s).
  for (const std::string controller : {"ftsmc", "ai-ftsmc"}) {
    INFO(controller);
    const std::vector<std::string> base{"controller.name=" + controller, "simulation.duration=5"};
    const auto as_written = fingerprint(run(paper51, base));
    for (const std::string variant : {"anti_windup=conditional", "anti_windup=back_calculation",
                                      "anti_windup=clamp", "adaptation_when_saturated=freeze"}) {
      if (controller == "ftsmc" && variant.rfind("adaptation", 0) == 0) continue;
      INFO(variant);
      auto overrides = base;
      overrides.push_back(controller + "." + variant);
      if (variant == "anti_windup=clamp") overrides.push_back(controller + ".integral_limit=10,10,10");
      CHECK(fingerprint(run(paper51, overrides)) == as_written);
    }
  }
  const std::vector<std::string> adaptive{"controller.name=adaptive-pt-ntsmc", "simulation.duration=4"};
  auto frozen = adaptive;
  frozen.push_back("adaptive-pt-ntsmc.adaptation_when_saturated=freeze");
  CHECK(fingerprint(run(paper51, frozen)) == fingerprint(run(paper51, adaptive)));
}

TEST_CASE("back-calculation with k_b = 0 gives the as-written run under saturation, and k_b > 0 stops the wind-up") {
  const std::vector<std::string> base{"controller.name=ftsmc", "simulation.duration=6"};
  const RunRecord as_written = run(paper52, base);
  auto zero = base;
  zero.insert(zero.end(), {"ftsmc.anti_windup=back_calculation", "ftsmc.anti_windup_gain=0"});
  CHECK(fingerprint(run(paper52, zero)) == fingerprint(as_written));
  auto five = base;
  five.push_back("ftsmc.anti_windup=back_calculation");
  const RunRecord fixed = run(paper52, five);
  // As written the integral winds up to hundreds of m/s and the commanded surge force grows past
  // 10^3 N; with back-calculation the command stays within a few times the 50 N limit.
  // The surge integral is the controller's first state (the same layout in both runs).
  const Scenario shape(load_scenario_values(paper52, base));
  const StateBlock& controller_state = shape.loop().layout().block(loop_state::controller_state);
  const double wound = std::abs(controller_state.in(as_written.simulation.y_final.data())[0]);
  const double held = std::abs(controller_state.in(fixed.simulation.y_final.data())[0]);
  CHECK(wound > 20.0);
  CHECK(held < 1.0);
  CHECK(fixed.metrics.iae[0] < 0.5 * as_written.metrics.iae[0]);
}

TEST_CASE("clamp needs its limit and every anti-windup key is reported in the controller's parameters") {
  CHECK_THROWS_AS(Scenario(load_scenario_values(paper52, {"controller.name=ftsmc", "ftsmc.anti_windup=clamp"})),
                  ConfigError);
  const Scenario sc(load_scenario_values(paper52, {"controller.name=ai-ftsmc", "ai-ftsmc.anti_windup=back_calculation",
                                                   "ai-ftsmc.anti_windup_gain=2",
                                                   "ai-ftsmc.adaptation_when_saturated=freeze"}));
  bool scheme_seen = false, gain_seen = false, freeze_seen = false;
  for (const auto& p : sc.controller().parameters()) {
    scheme_seen = scheme_seen || (p.name == "anti_windup" && p.text == "back_calculation");
    gain_seen = gain_seen || (p.name == "anti_windup_gain" && p.numbers == std::vector<double>{2.0});
    freeze_seen = freeze_seen || (p.name == "adaptation_when_saturated" && p.text == "freeze");
  }
  CHECK(scheme_seen);
  CHECK(gain_seen);
  CHECK(freeze_seen);
}

TEST_CASE("a law names the signals of what its anti-windup did only for the schemes it has in use") {
  AntiWindupParameters p;
  CHECK(windup_signal_names(p, {.integral = true, .estimate = true}).empty());  // as written: nothing to report
  p.scheme = AntiWindupScheme::back_calculation;
  CHECK(windup_signal_names(p, {.integral = true}) == std::vector<std::string>{"anti_windup_correction"});
  CHECK(windup_signal_names(p, {.estimate = true}).empty());  // a law without an integral state has no such scheme
  p.estimate = EstimateUnderSaturation::freeze;
  CHECK(windup_signal_names(p, {.integral = true, .estimate = true}) ==
        std::vector<std::string>{"anti_windup_correction", "estimate_freeze_correction"});
  // The correction is the largest change of one component of the rate, whatever its sign.
  CHECK(windup_correction(Vec3(1.0, -2.0, 0.5), Vec3(1.0, 1.0, 0.0)) == Approx(3.0));
  CHECK(windup_correction(Vec3(1.0, 2.0, 3.0), Vec3(1.0, 2.0, 3.0)) == 0.0);
}
