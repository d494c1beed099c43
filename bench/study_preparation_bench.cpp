// The time a study takes to check and identify itself before its first run (studies/execution/
// study_runner.cpp, `prepare`) against its number of runs: a grid's representative points are
// resolved, not its runs, so the time of a range grid does not grow with N, and that of a listed
// axis grows with the values listed (the study's input). Each study is stopped where preparation
// ends by an output.max_bytes no study meets, so only the preparation is timed.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"

namespace {

void prepare_only(const std::string& grid, benchmark::State& state) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "usvtrack-preparation-bench";
  fs::remove_all(dir);
  fs::create_directories(dir);
  usv::SweepRequest request;
  request.config = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";
  request.overrides = {"output.timeseries=false", "output.max_bytes=1"};
  request.grids = {grid};
  request.out_dir = dir.string();
  request.options.progress.quiet = true;
  const usv::StudyPlan plan = usv::plan_sweep(request);
  for (auto _ : state) {
    try {
      usv::run_planned_study(plan);
      state.SkipWithError("the study ran: output.max_bytes did not stop it");
    } catch (const usv::ConfigError&) {
      // refused where preparation ends, as intended
    }
  }
  fs::remove_all(dir);
}

// solver.max_steps=100000..100000+N-1: a range, held as its two ends.
void BM_prepare_range_grid(benchmark::State& state) {
  prepare_only("solver.max_steps=100000.." + std::to_string(100000 + state.range(0) - 1), state);
  state.counters["runs"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_prepare_range_grid)->Arg(10)->Arg(10000)->Arg(10000000)->Arg(1000000000)->Unit(benchmark::kMillisecond);

// N listed values of one key.
void BM_prepare_listed_axis(benchmark::State& state) {
  std::string grid = "pt-ntsmc.predefined_time=";
  for (long i = 0; i < state.range(0); ++i) grid += (i ? "," : "") + std::to_string(1.0 + 1e-5 * static_cast<double>(i));
  prepare_only(grid, state);
  state.counters["runs"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_prepare_listed_axis)->Arg(10)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
