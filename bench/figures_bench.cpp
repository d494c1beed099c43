// Drawing the figures of `usvtrack reproduce`: one Python process per study (the import of
// matplotlib each time) against one run of scripts/plot.py for every study, at 1 and 2 workers.
// The folders are the shipped plan's studies without the Monte Carlo of seas (claims.seeds = 0),
// run once without figures into a temporary folder. The drawing happens in child processes, so
// the time is wall time and the counter child_cpu_s is the children's CPU (getrusage).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/reproduce.hpp"
#include "usvtrack/studies/reports/figures.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& work_dir() {
  static const fs::path dir = fs::temp_directory_path() / "usvtrack-figures-bench";
  return dir;
}

// The study folders, run once per process.
const std::vector<std::string>& study_folders() {
  static const std::vector<std::string> folders = [] {
    fs::remove_all(work_dir());
    fs::create_directories(work_dir() / "out");
    for (const char* config : {"paper-5.1.ini", "paper-5.2.ini"})
      fs::copy_file(fs::path(USVTRACK_SOURCE_DIR) / "configs" / config, work_dir() / config);
    std::ifstream in(fs::path(USVTRACK_SOURCE_DIR) / "configs" / "reproduce.ini");
    std::stringstream plan;
    plan << in.rdbuf();
    std::string text = plan.str();
    const std::string seeds = "claims.seeds = 10";
    if (const auto at = text.find(seeds); at != std::string::npos) text.replace(at, seeds.size(), "claims.seeds = 0");
    std::ofstream(work_dir() / "reproduce.ini") << text;
    usv::ReproduceRequest request;
    request.plan_path = (work_dir() / "reproduce.ini").string();
    request.out_dir = (work_dir() / "out").string();
    request.figures = false;
    request.options.jobs = 2;
    request.options.progress.quiet = true;
    const usv::ReproduceOutcome outcome = usv::run_reproduce(request);
    std::vector<std::string> out;
    for (const auto& study : outcome.studies) out.push_back((work_dir() / "out" / study.plan->name).string());
    return out;
  }();
  return folders;
}

double children_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

const std::string& plot_script() {
  static const std::string script = std::string(USVTRACK_SOURCE_DIR) + "/scripts/plot.py";
  return script;
}

void report(benchmark::State& state, double cpu_before, long processes, bool all_drawn) {
  if (!all_drawn) state.SkipWithError("a folder's figures were not drawn (see its figures/plot.log)");
  state.counters["child_cpu_s"] = benchmark::Counter(children_cpu_s() - cpu_before, benchmark::Counter::kAvgIterations);
  state.counters["python_processes"] = static_cast<double>(processes);
}

// As before: the import check, then one run of the script per study folder.
void BM_figures_one_process_per_study(benchmark::State& state) {
  const auto& folders = study_folders();
  const double cpu_before = children_cpu_s();
  bool all_drawn = true;
  for (auto _ : state) {
    const usv::PlottingTool tool = usv::find_plotting_tool(plot_script());
    for (const auto& folder : folders) all_drawn = usv::plot_folder(tool, folder).ok && all_drawn;
  }
  report(state, cpu_before, 1 + static_cast<long>(folders.size()), all_drawn);
}
BENCHMARK(BM_figures_one_process_per_study)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

// The import check, then one run of the script for every folder, with state.range(0) workers.
void BM_figures_one_run(benchmark::State& state) {
  const auto& folders = study_folders();
  const double cpu_before = children_cpu_s();
  bool all_drawn = true;
  for (auto _ : state) {
    const usv::PlottingTool tool = usv::find_plotting_tool(plot_script());
    for (const auto& result : usv::plot_folders(tool, folders, (work_dir() / "plot.log").string(),
                                                static_cast<unsigned>(state.range(0))))
      all_drawn = result.ok && all_drawn;
  }
  report(state, cpu_before, 2, all_drawn);
}
BENCHMARK(BM_figures_one_run)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(work_dir(), ec);
  return 0;
}
