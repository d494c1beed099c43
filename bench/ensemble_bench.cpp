// What an ensemble member costs against the same `run`: a paired ensemble of paper-5.2 (adaptive
// PT-NTSMC against AI-FTSMC with conditional anti-windup) over the initial state, the sea state and
// the model's uncertainty, at --jobs 1 and 2, and one run of each controller made as `usvtrack run`
// makes it (the config read, the values resolved, the scenario built, the run executed, its
// summary.json written). The per-run counters of the two are the comparison docs/PERFORMANCE.md
// quotes.
//
// USVTRACK_BENCH_MEMBERS (default 1000) and USVTRACK_BENCH_DURATION (simulated seconds, default 50:
// the paper's run) set the size; the ensemble writes no time series (output.timeseries=false), as the
// run does not either.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace {

namespace fs = std::filesystem;

const char* const config = USVTRACK_SOURCE_DIR "/configs/paper-5.2.ini";
const std::vector<std::string> controllers{"adaptive-pt-ntsmc", "ai-ftsmc[anti_windup=conditional]"};

long env_long(const char* name, long otherwise) {
  const char* text = std::getenv(name);
  return text && *text ? std::atol(text) : otherwise;
}

std::string duration() { return std::to_string(env_long("USVTRACK_BENCH_DURATION", 50)); }

std::vector<std::string> base_overrides() {
  return {"simulation.duration=" + duration(), "output.timeseries=false"};
}

void BM_ensemble_paired_paper52(benchmark::State& state) {
  const long members = env_long("USVTRACK_BENCH_MEMBERS", 1000);
  const fs::path out = fs::temp_directory_path() / "usvtrack-ensemble-bench";
  usv::EnsembleRequest request;
  request.config = config;
  request.overrides = base_overrides();
  request.members = members;
  request.design = "lhs";
  request.seed = 1;
  request.controllers = controllers;
  request.vary = {"initial.eta.x ~ uniform(-3, 1)", "initial.eta.psi ~ uniform(-1, 0.5)",
                  "waves.significant_height ~ uniform(0.01, 0.04)", "waves.main_direction ~ uniform(0, 360)",
                  "waves.seed ~ integer(1, 1000000)", "vessel.uncertainty_scale ~ uniform(0, 0.3)"};
  request.out_dir = out.string();
  request.options.jobs = static_cast<unsigned>(state.range(0));
  request.options.progress.quiet = true;
  std::size_t runs = 0, failed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    fs::create_directories(out);
    state.ResumeTiming();
    const usv::StudyPlan plan = usv::plan_ensemble(request);  // the draws and every member's values
    const usv::StudyTally tally = usv::run_planned_study(plan);
    runs = tally.runs;
    failed = tally.failed;
  }
  fs::remove_all(out);
  state.counters["members"] = static_cast<double>(members);
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["failed_runs"] = static_cast<double>(failed);
  // Seconds of the whole study per run, the study's preparation and tables included.
  state.counters["s_per_run"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsIterationInvariantRate |
                                                                                benchmark::Counter::kInvert);
}
BENCHMARK(BM_ensemble_paired_paper52)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One run as `usvtrack run --config paper-5.2.ini --controller C --out DIR` makes it, both controllers
// in turn (the members' draws do not change what a run costs to build or record).
void BM_run_paper52(benchmark::State& state) {
  const fs::path out = fs::temp_directory_path() / "usvtrack-ensemble-bench-run";
  const std::string controller = state.range(0) == 0 ? "adaptive-pt-ntsmc" : "ai-ftsmc";
  std::vector<std::string> overrides = base_overrides();
  overrides.push_back("controller.name=" + controller);
  if (state.range(0) == 1) overrides.push_back("ai-ftsmc.anti_windup=conditional");
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    fs::create_directories(out);
    state.ResumeTiming();
    const usv::Scenario scenario(usv::load_scenario_values(config, overrides));
    const usv::RunRecord record = usv::execute_run(scenario, out.string());
    benchmark::DoNotOptimize(record.metrics.iae);
  }
  fs::remove_all(out);
  state.SetLabel(controller);
}
BENCHMARK(BM_run_paper52)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
