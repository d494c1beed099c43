#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

namespace {

struct CrossCheckRun {
  Vec3 iae;
  std::vector<double> y_final;
  std::size_t state_size = 0;  // eta, nu and the controller's states; the integrals follow
};

CrossCheckRun run_config(const std::string& config, std::vector<std::string> overrides) {
  const Scenario scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/" + config, overrides));
  const RunRecord record = execute_run(scenario, "");
  REQUIRE(record.status == RunStatus::completed);
  const StateBlock& controller_state = scenario.loop().layout().block(loop_state::controller_state);
  return {record.metrics.iae, record.simulation.y_final, controller_state.offset + controller_state.size};
}

double max_relative_iae_difference(const CrossCheckRun& a, const CrossCheckRun& b) {
  return ((a.iae - b.iae).cwiseAbs().array() / b.iae.cwiseAbs().array()).maxCoeff();
}

// max |y_i - y_i'| over eta, nu and the controller's states at the final time (m, rad, m/s,
// rad/s and the adaptive estimate alike).
double max_state_difference(const CrossCheckRun& a, const CrossCheckRun& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.state_size; ++i) worst = std::max(worst, std::abs(a.y_final[i] - b.y_final[i]));
  return worst;
}

}  // namespace

TEST_CASE("CVODE BDF and fixed-step RK4 agree on section 5.1's PT-NTSMC run: IAE and final state") {
  // 2 s hold the whole convergence (T = 1 s), which is where the IAE is made. The first 0.5 s are
  // stiff for an explicit method: RK4 at 1e-4 s ends t = 0.5 s 3.5e-4 m away from BDF, at 5e-5 s
  // 1.1e-5 m, from 2e-5 s on within 2e-12 m. So 2e-5 s, against BDF at rtol 1e-8, atol 1e-10 (tighter
  // than the config's, so that the comparison measures the two integrators, not the default tolerance).
  const std::vector<std::string> span{"simulation.duration=2", "solver.method=bdf", "solver.rtol=1e-8",
                                      "solver.atol=1e-10"};
  const auto bdf = run_config("paper-5.1.ini", span);
  const auto rk4 = run_config("paper-5.1.ini", {"simulation.duration=2", "solver.method=rk4", "solver.step=2e-5"});
  const double iae_difference = max_relative_iae_difference(rk4, bdf);
  const double state_difference = max_state_difference(rk4, bdf);
  INFO("relative IAE difference " << iae_difference << ", final state difference " << state_difference);
  // Measured: 1.4e-8 (IAE) and 1.2e-8 (state), the size of BDF's own error at rtol 1e-8. The bounds
  // leave two decades for other compilers and CPUs and still fail for any RK4 step that does not
  // resolve the transient (3e-4 at 1e-4 s).
  CHECK(iae_difference < 1e-6);
  CHECK(state_difference < 1e-6);
}

TEST_CASE("CVODE BDF and fixed-step RK4 agree on section 5.2's adaptive PT-NTSMC run under waves and saturation") {
  // 10 s cover T = 3 s and the adaptive estimate's rise; the saturation of eq. (60) keeps the loop
  // gentle enough for RK4 at 1e-3 s (0.55 s peak wave period: 550 steps per period).
  // BDF at rtol 1e-8, atol 1e-10 rather than the config's Adams at 1e-6 (whose own state error,
  // 6e-6, would be what the test measured).
  const std::vector<std::string> span{"simulation.duration=10", "solver.method=bdf", "solver.rtol=1e-8",
                                      "solver.atol=1e-10"};
  const auto bdf = run_config("paper-5.2.ini", span);
  const auto rk4 = run_config("paper-5.2.ini", {"simulation.duration=10", "solver.method=rk4", "solver.step=1e-3"});
  const double iae_difference = max_relative_iae_difference(rk4, bdf);
  const double state_difference = max_state_difference(rk4, bdf);
  INFO("relative IAE difference " << iae_difference << ", final state difference " << state_difference);
  // Measured: 7.9e-8 (IAE) and 1.4e-7 (state), the same with ARKODE's RK4 as with the hand-written
  // loop it replaced (the two end within 2.3e-13 of each other). The bounds: 1e-5 for the IAE, far
  // under the percent-level gaps between the controllers of Table 4, and 1e-6 for the state.
  CHECK(iae_difference < 1e-5);
  CHECK(state_difference < 1e-6);
}

TEST_CASE("CVODE BDF and ARKODE's adaptive Dormand-Prince pair agree on section 5.2's run under waves and saturation") {
  // The same 10 s and BDF reference as above; erk at the same tolerances, set through the config keys.
  const std::vector<std::string> span{"simulation.duration=10", "solver.method=bdf", "solver.rtol=1e-8",
                                      "solver.atol=1e-10"};
  const auto bdf = run_config("paper-5.2.ini", span);
  const auto erk = run_config("paper-5.2.ini", {"simulation.duration=10", "solver.method=erk",
                                                "solver.erk_pair=dormand_prince_5", "solver.rtol=1e-8",
                                                "solver.atol=1e-10"});
  const double iae_difference = max_relative_iae_difference(erk, bdf);
  const double state_difference = max_state_difference(erk, bdf);
  INFO("relative IAE difference " << iae_difference << ", final state difference " << state_difference);
  // Both are held to 1e-8; the bounds are those of the RK4 check above.
  CHECK(iae_difference < 1e-5);
  CHECK(state_difference < 1e-6);
}
