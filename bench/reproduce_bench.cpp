// `usvtrack reproduce` without figures: every study of configs/reproduce.ini, in this process,
// into a temporary folder that is removed afterwards.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "usvtrack/studies/drivers/reproduce.hpp"

namespace {

void BM_reproduce_without_figures(benchmark::State& state) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "usvtrack-reproduce-bench";
  std::size_t runs = 0, failed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    fs::create_directories(out);
    state.ResumeTiming();
    usv::ReproduceRequest request;
    request.plan_path = USVTRACK_SOURCE_DIR "/configs/reproduce.ini";
    request.out_dir = out.string();
    request.figures = false;
    request.options.jobs = static_cast<unsigned>(state.range(0));
    request.options.progress.quiet = true;
    const usv::ReproduceOutcome outcome = usv::run_reproduce(request);
    failed = outcome.failed_runs;
    runs = 0;
    for (const auto& study : outcome.studies) runs += study.outcome.results.size() + study.seas_runs;
  }
  fs::remove_all(out);
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["failed_runs"] = static_cast<double>(failed);
}
BENCHMARK(BM_reproduce_without_figures)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
