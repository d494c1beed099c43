#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/integrators/test_systems.hpp"
#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/integrators/cvode_solver.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;
using namespace usv::test_systems;

namespace {

RunRecord run_config(const std::string& config, const std::vector<std::string>& overrides) {
  const Scenario scenario(load_scenario_values(std::string(USVTRACK_SOURCE_DIR) + "/configs/" + config, overrides));
  RunRecord record = execute_run(scenario, "");
  REQUIRE(record.status == RunStatus::completed);
  return record;
}

double max_relative_difference(const Vec3& a, const Vec3& b) {
  return ((a - b).cwiseAbs().array() / b.cwiseAbs().array()).maxCoeff();
}

}  // namespace

TEST_CASE("Adams with fixed-point iteration reproduces a known solution within its tolerance and forms no Jacobian") {
  for (int depth : {0, 2}) {
    SolverOptions opt;
    opt.method = IntegrationMethod::adams;
    opt.nonlinear_solver = NonlinearSolver::fixed_point;
    opt.anderson_depth = depth;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    Recorder rec;
    const auto result = simulate(Oscillator{}, {1.0, 0.0}, {0.0, 10.0, 0.5}, opt, &rec);
    REQUIRE(result.completed);
    REQUIRE(rec.times.size() == 21);
    for (std::size_t k = 0; k < rec.times.size(); ++k) CHECK(rec.values[k] == Approx(std::cos(rec.times[k])).margin(1e-7));
    CHECK(result.stats.jacobian_evals == 0);
    CHECK(result.stats.jacobian_rhs_evals == 0);
    CHECK(result.stats.nonlinear_iterations >= result.stats.steps);
  }
}

TEST_CASE("a negative Anderson depth is refused with the value and what is allowed") {
  SolverOptions opt;
  opt.method = IntegrationMethod::adams;
  opt.nonlinear_solver = NonlinearSolver::fixed_point;
  opt.anderson_depth = -1;
  CHECK_THROWS_WITH(CvodeSolver(Oscillator{}, 0.0, {1.0, 0.0}, opt),
                    Catch::Contains("anderson_depth = -1") && Catch::Contains("allowed"));
}

TEST_CASE("on section 5.2's adaptive PT-NTSMC run the fixed-point iteration agrees with Newton's to the tolerance") {
  // 6 s hold the convergence (T = 3 s) and the start of the steady tracking under waves, where
  // the IAE is made. The config's Adams at rtol 1e-6 is within 3.9e-7 of an rtol-1e-12 solution in
  // IAE (docs/PERFORMANCE.md); the two iterations solve the same corrector equation to a fraction
  // of that tolerance, so they must agree well inside 1e-5 relative.
  const std::vector<std::string> span{"simulation.duration=6", "output.timeseries=false"};
  std::vector<std::string> fixed = span;
  fixed.push_back("solver.nonlinear_solver=fixed_point");
  const RunRecord newton = run_config("paper-5.2.ini", span);
  const RunRecord fixed_point = run_config("paper-5.2.ini", fixed);
  CHECK(max_relative_difference(fixed_point.metrics.iae, newton.metrics.iae) < 1e-5);
  CHECK(max_relative_difference(fixed_point.metrics.itae, newton.metrics.itae) < 1e-5);
  CHECK(fixed_point.simulation.stats.jacobian_evals == 0);
  CHECK(newton.simulation.stats.jacobian_evals > 0);
}

TEST_CASE("solver.anderson_depth acts only with the fixed-point iteration and is bounded") {
  const std::string config = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini";
  CHECK_THROWS_WITH(load_scenario_values(config, {"solver.nonlinear_solver=fixed_point", "solver.anderson_depth=21"}),
                    Catch::Contains("solver.anderson_depth"));
  CHECK_THROWS_WITH(load_scenario_values(config, {"solver.nonlinear_solver=secant"}),
                    Catch::Contains("solver.nonlinear_solver") && Catch::Contains("fixed_point"));
  const Scenario scenario(load_scenario_values(config, {"solver.nonlinear_solver=fixed_point", "solver.anderson_depth=3"}));
  CHECK(scenario.solver_options().nonlinear_solver == NonlinearSolver::fixed_point);
  CHECK(scenario.solver_options().anderson_depth == 3);
}
