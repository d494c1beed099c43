// Whole-run and right-hand-side costs of the paper's scenarios, with the solver's counts.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "usvtrack/integrators/cvode_solver.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace {

usv::ParameterValues scenario_values(const std::string& config, std::vector<std::string> overrides) {
  overrides.push_back("output.timeseries=false");
  return usv::load_scenario_values(USVTRACK_SOURCE_DIR "/configs/" + config, overrides);
}

// One right-hand side at a state along the run: t = 0.3 s (before T) and the initial state.
void rhs_benchmark(benchmark::State& state, const usv::ParameterValues& values) {
  const usv::Scenario scenario(values);
  std::vector<double> y = scenario.initial_state(), ydot(y.size());
  double t = 0.3;
  for (auto _ : state) {
    scenario.loop().rhs(t, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    // A new t each time: the closed loop keeps the reference of the last t.
    t += 1e-9;
  }
}

void BM_rhs_paper51_pt_ntsmc(benchmark::State& state) { rhs_benchmark(state, scenario_values("paper-5.1.ini", {})); }
BENCHMARK(BM_rhs_paper51_pt_ntsmc);

void BM_rhs_paper52_adaptive(benchmark::State& state) { rhs_benchmark(state, scenario_values("paper-5.2.ini", {})); }
BENCHMARK(BM_rhs_paper52_adaptive);

// A whole run; counters: the solver's steps, RHS evaluations (the integrals included), error-test and
// nonlinear-solver failures.
void run_benchmark(benchmark::State& state, const usv::ParameterValues& values) {
  const usv::Scenario scenario(values);
  long steps = 0, rhs = 0, error_test_failures = 0, nonlinear_failures = 0;
  std::string status;
  for (auto _ : state) {
    const auto record = usv::execute_run(scenario);
    steps = record.simulation.stats.steps;
    rhs = record.simulation.stats.rhs_evals;
    error_test_failures = record.simulation.stats.error_test_failures;
    nonlinear_failures = record.simulation.stats.nonlinear_failures;
    status = usv::to_string(record.status);
    benchmark::DoNotOptimize(record.metrics.iae.data());
  }
  if (status != "completed") state.SkipWithError(("the run " + status).c_str());
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs_evals"] = static_cast<double>(rhs);
  state.counters["err_fails"] = static_cast<double>(error_test_failures);
  state.counters["nl_fails"] = static_cast<double>(nonlinear_failures);
}

void BM_run_paper51_pt_ntsmc(benchmark::State& state) { run_benchmark(state, scenario_values("paper-5.1.ini", {})); }
BENCHMARK(BM_run_paper51_pt_ntsmc)->Unit(benchmark::kMillisecond);

void BM_run_paper52_adaptive_40s(benchmark::State& state) {
  run_benchmark(state, scenario_values("paper-5.2.ini", {"simulation.duration=40"}));
}
BENCHMARK(BM_run_paper52_adaptive_40s)->Unit(benchmark::kMillisecond);

// The same run with CVODE's fixed-point iteration instead of Newton's method (no difference-quotient
// Jacobian, no linear solve); the argument is the Anderson acceleration depth.
void BM_run_paper52_adaptive_40s_fixed_point(benchmark::State& state) {
  run_benchmark(state, scenario_values("paper-5.2.ini", {"simulation.duration=40", "solver.nonlinear_solver=fixed_point",
                                                         "solver.anderson_depth=" + std::to_string(state.range(0))}));
}
BENCHMARK(BM_run_paper52_adaptive_40s_fixed_point)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond);

// The same run with the single-precision wave kernel (waves.kernel_precision = single).
void BM_run_paper52_adaptive_40s_single(benchmark::State& state) {
  run_benchmark(state, scenario_values("paper-5.2.ini", {"simulation.duration=40", "waves.kernel_precision=single"}));
}
BENCHMARK(BM_run_paper52_adaptive_40s_single)->Unit(benchmark::kMillisecond);

void BM_rhs_paper52_adaptive_single(benchmark::State& state) {
  rhs_benchmark(state, scenario_values("paper-5.2.ini", {"waves.kernel_precision=single"}));
}
BENCHMARK(BM_rhs_paper52_adaptive_single);

// The same run with ARKODE's adaptive Dormand-Prince pair at the config's tolerances (solver.method = erk).
void BM_run_paper52_adaptive_40s_erk(benchmark::State& state) {
  run_benchmark(state, scenario_values("paper-5.2.ini", {"simulation.duration=40", "solver.method=erk"}));
}
BENCHMARK(BM_run_paper52_adaptive_40s_erk)->Unit(benchmark::kMillisecond);

// paper-5.1 with Adams and either iteration: its first 0.5 s are stiff (docs/PERFORMANCE.md), which
// is what keeps it on BDF with Newton.
void BM_run_paper51_pt_ntsmc_adams(benchmark::State& state) {
  run_benchmark(state, scenario_values("paper-5.1.ini", {"solver.method=adams", state.range(0) ? "solver.nonlinear_solver=fixed_point"
                                                                                                : "solver.nonlinear_solver=newton"}));
}
BENCHMARK(BM_run_paper51_pt_ntsmc_adams)->ArgName("fixed_point")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Building a run: the scenario (wave realization and kernel tables, eq. 41's solve).
void build_benchmark(benchmark::State& state, const usv::ParameterValues& values) {
  for (auto _ : state) {
    const usv::Scenario scenario(values);
    benchmark::DoNotOptimize(&scenario);
  }
}

void BM_build_scenario_paper52(benchmark::State& state) { build_benchmark(state, scenario_values("paper-5.2.ini", {})); }
BENCHMARK(BM_build_scenario_paper52)->Unit(benchmark::kMicrosecond);

void BM_build_scenario_paper51(benchmark::State& state) { build_benchmark(state, scenario_values("paper-5.1.ini", {})); }
BENCHMARK(BM_build_scenario_paper51)->Unit(benchmark::kMicrosecond);

// Creating and freeing the CVODE objects of a run (memory, dense matrix and linear solver, root
// functions, quadratures): what keeping them between the runs of a study would save.
void BM_solver_setup_paper52(benchmark::State& state) {
  const usv::Scenario scenario(scenario_values("paper-5.2.ini", {}));
  const std::vector<double> y0 = scenario.initial_state();
  for (auto _ : state) {
    const usv::CvodeSolver solver(scenario.loop(), scenario.span().t0, y0, scenario.solver_options());
    benchmark::DoNotOptimize(solver.y());
  }
}
BENCHMARK(BM_solver_setup_paper52)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
