// Whole-run and right-hand-side costs of the paper-5.1 scenario.
#include <benchmark/benchmark.h>

#include <vector>

#include "studies/run.hpp"
#include "studies/scenario.hpp"

namespace {

usv::ParameterValues paper_51() {
  return usv::load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {"output.timeseries=false"});
}

void BM_rhs_paper51_pt_ntsmc(benchmark::State& state) {
  const usv::Scenario scenario(paper_51());
  std::vector<double> y = scenario.initial_state(), ydot(y.size());
  double t = 0.3;
  for (auto _ : state) {
    scenario.loop().rhs(t, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
}
BENCHMARK(BM_rhs_paper51_pt_ntsmc);

void BM_run_paper51_pt_ntsmc(benchmark::State& state) {
  const usv::Scenario scenario(paper_51());
  long steps = 0, rhs = 0;
  for (auto _ : state) {
    const auto record = usv::execute_run(scenario);
    steps = record.simulation.stats.steps;
    rhs = record.simulation.stats.rhs_evals;
    benchmark::DoNotOptimize(record.metrics.iae.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs_evals"] = static_cast<double>(rhs);
}
BENCHMARK(BM_run_paper51_pt_ntsmc)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
