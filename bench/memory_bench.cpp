// Peak heap of a run against its simulated length, and of a study against its number of runs.
// Every operator new/delete of this executable is counted, so the numbers are exact bytes of
// live heap, not page-granular RSS. Counter peak_heap_bytes: the peak above what was live
// before the run (or study) started.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"

namespace {

std::atomic<long long> live_bytes{0}, peak_bytes{0};

void note_allocation(std::size_t n) {
  const long long now = live_bytes.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n);
  long long peak = peak_bytes.load();
  while (now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {
  }
}

}  // namespace

// The size is stored in front of each block so that delete knows what it frees.
void* operator new(std::size_t n) {
  auto* p = static_cast<std::size_t*>(std::malloc(n + sizeof(std::max_align_t)));
  if (!p) throw std::bad_alloc();
  *p = n;
  note_allocation(n);
  return reinterpret_cast<char*>(p) + sizeof(std::max_align_t);
}
void operator delete(void* q) noexcept {
  if (!q) return;
  auto* p = reinterpret_cast<std::size_t*>(static_cast<char*>(q) - sizeof(std::max_align_t));
  live_bytes.fetch_sub(static_cast<long long>(*p));
  std::free(p);
}
void operator delete(void* q, std::size_t) noexcept { operator delete(q); }

namespace {

long long start_measuring() {
  const long long base = live_bytes.load();
  peak_bytes.store(base);
  return base;
}

void BM_run_peak_heap(benchmark::State& state) {
  const std::string duration = std::to_string(state.range(0));
  const auto values = usv::load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini",
                                                {"output.timeseries=false", "simulation.duration=" + duration});
  long long peak = 0;
  for (auto _ : state) {
    const long long base = start_measuring();
    {
      const usv::Scenario scenario(values);
      const auto record = usv::execute_run(scenario);
      benchmark::DoNotOptimize(record.metrics.iae.data());
    }
    peak = peak_bytes.load() - base;
  }
  state.counters["peak_heap_bytes"] = static_cast<double>(peak);
}
BENCHMARK(BM_run_peak_heap)->Arg(50)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond)->Iterations(1);

// A sweep of N runs through run_planned_study, writing everything a sweep writes (runs.csv, timings.csv,
// study.json, the journal, a summary.json per run) into a scratch folder.
long long sweep_peak(const std::string& grid, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("usvtrack-memory-bench-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  usv::SweepRequest request;
  request.config = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";
  request.overrides = {"output.timeseries=false", "simulation.duration=0.5"};
  request.grids = {grid};
  request.out_dir = dir.string();
  request.options.jobs = 1;
  request.options.progress.quiet = true;
  const usv::StudyPlan plan = usv::plan_sweep(request);
  const long long base = start_measuring();
  const usv::StudyTally tally = usv::run_planned_study(plan);
  benchmark::DoNotOptimize(tally.failed);
  const long long peak = peak_bytes.load() - base;
  fs::remove_all(dir);
  return peak;
}

// The runs differ in solver.max_steps, an integer range: the grid is two numbers whatever N is.
void BM_sweep_peak_heap(benchmark::State& state) {
  const auto runs = state.range(0);
  long long peak = 0;
  for (auto _ : state)
    peak = sweep_peak("solver.max_steps=100000.." + std::to_string(100000 + runs - 1), "range");
  state.counters["peak_heap_bytes"] = static_cast<double>(peak);
  state.counters["bytes_per_run"] = static_cast<double>(peak) / static_cast<double>(runs);
}
BENCHMARK(BM_sweep_peak_heap)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

// The runs differ in initial.eta, N listed values: the grid itself, the study's input, is held.
void BM_sweep_listed_grid_peak_heap(benchmark::State& state) {
  const auto runs = state.range(0);
  std::string grid = "initial.eta=";
  for (long i = 0; i < runs; ++i)
    grid += (i ? ";" : "") + std::string("-1,") + std::to_string(-2.0 + 1e-4 * static_cast<double>(i)) + ",-pi/6";
  long long peak = 0;
  for (auto _ : state) peak = sweep_peak(grid, "listed");
  state.counters["peak_heap_bytes"] = static_cast<double>(peak);
  state.counters["bytes_per_run"] = static_cast<double>(peak) / static_cast<double>(runs);
}
BENCHMARK(BM_sweep_listed_grid_peak_heap)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
