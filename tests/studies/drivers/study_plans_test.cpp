#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/waves/wave_disturbance.hpp"
#include "usvtrack/studies/drivers/study_plans.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/execution/summary_values.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using usv::testing::read_csv_table;
using usv::testing::scratch_path;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";
const std::string paper52 = USVTRACK_SOURCE_DIR "/configs/paper-5.2.ini";

StudyOptions quiet(const std::string& label) {
  StudyOptions options;
  options.jobs = 1;
  options.progress.quiet = true;
  options.label = label;
  return options;
}

template <class Request>
Request request_of(const std::string& config, std::vector<std::string> overrides, const std::string& label) {
  Request r;
  r.config = config;
  r.overrides = std::move(overrides);
  r.out_dir = "unused";
  r.options = quiet(label);
  return r;
}

// The same request as the command line reads it (a path) and as Python gives it (the config a
// Scenario read, its keywords).
template <class Request>
Request as_python(Request r) {
  r.source = std::make_shared<const ScenarioSource>(r.config);
  r.config.clear();
  return r;
}

void require_same_runs(const StudyPlan& a, const StudyPlan& b) {
  REQUIRE(a.runs.size() == b.runs.size());
  CHECK(a.override_items() == b.override_items());
  CHECK(a.config_path() == b.config_path());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const StudyRunSpec x = a.runs.at(i), y = b.runs.at(i);
    CHECK(x.label == y.label);
    CHECK(x.parameters == y.parameters);
    CHECK(x.overrides == y.overrides);
    CHECK(x.integers == y.integers);
    CHECK(x.subdir == y.subdir);
  }
  CHECK(check_study(a) == check_study(b));
}

std::string refusal(const std::function<void()>& make) {
  try {
    make();
  } catch (const ConfigError& e) {
    return e.what();
  }
  FAIL("no ConfigError");
  return "";
}

std::unique_ptr<Disturbance> waves_of(const ParameterValues& values) {
  return DisturbanceRegistry::instance().find("waves")->create(ParameterView(values, "waves."));
}

}  // namespace

TEST_CASE("a plan from the command line's words and one from Python's keywords have the same runs and fingerprint") {
  auto mc = request_of<MonteCarloRequest>(paper52, {"simulation.duration=1"}, "montecarlo");
  mc.seeds = 5;
  mc.first_seed = 40;
  mc.controller = "ftsmc";
  require_same_runs(plan_montecarlo(mc), plan_montecarlo(as_python(mc), python_plan_words()));

  auto sweep = request_of<SweepRequest>(paper51, {"simulation.duration=1"}, "sweep");
  sweep.grids = {"pt-ntsmc.predefined_time=1,2", "initial.nu=0,0,0;0.1,0,0"};
  require_same_runs(plan_sweep(sweep), plan_sweep(as_python(sweep), python_plan_words()));

  auto compare = request_of<CompareRequest>(paper51, {"simulation.duration=1"}, "compare");
  compare.controllers = {"pt-ntsmc", "ftsmc[anti_windup=clamp,integral_limit=(1,1,0.5)]"};
  require_same_runs(plan_compare(compare), plan_compare(as_python(compare), python_plan_words()));

  // The fingerprint is that of the study's definition: another first seed is another study.
  auto later = mc;
  later.first_seed = 41;
  CHECK(check_study(plan_montecarlo(later)) != check_study(plan_montecarlo(mc)));
}

TEST_CASE("a Monte Carlo plan holds its seeds as an integer range and the study's implied keys") {
  auto r = request_of<MonteCarloRequest>(paper52, {"simulation.duration=1"}, "montecarlo");
  r.seeds = 1000000;
  r.first_seed = 3;
  const StudyPlan plan = plan_montecarlo(r);
  REQUIRE(plan.seeds);
  CHECK(plan.seeds->key == "waves.seed");
  CHECK(plan.seeds->first == 3);
  CHECK(plan.seeds->last() == 1000002);
  CHECK(plan.runs.size() == 1000000);
  CHECK(plan.runs.at(999999).integers == std::vector<std::pair<std::string, long>>{{"waves.seed", 1000002}});
  CHECK(plan.runs.at(999999).overrides.empty());
  // The runs write no time series and do write errors.csv, unless the config or an override says.
  CHECK(plan.override_items() ==
        std::vector<std::string>{"output.errors=true", "output.timeseries=false", "simulation.duration=1"});
  r.overrides.push_back("output.timeseries=true");
  CHECK(plan_montecarlo(r).override_items() ==
        std::vector<std::string>{"output.errors=true", "simulation.duration=1", "output.timeseries=true"});
}

TEST_CASE("each refusal of a plan is made once, in the words of the front end that gave the value") {
  const PlanWords python = python_plan_words();
  auto mc = request_of<MonteCarloRequest>(paper52, {}, "montecarlo");
  mc.seeds = 0;
  CHECK_THAT(refusal([&] { plan_montecarlo(mc); }), Catch::StartsWith("--seeds 0:") && Catch::Contains("at least 1"));
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }), Catch::StartsWith("seeds = 0:"));
  mc.seeds = 2;
  mc.first_seed = -5;
  CHECK_THAT(refusal([&] { plan_montecarlo(mc); }), Catch::Contains("--first-seed -5") && Catch::Contains("0 <= value"));
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }), Catch::Contains("first_seed = -5"));
  mc.first_seed = 9007199254740992L;  // the schema's largest seed: a second one is past it
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }),
             Catch::Contains("seeds = 2 from first_seed = 9007199254740992 (the last seed, 9007199254740993)"));
  mc.first_seed = 1;
  mc.seed_key = "waves.sed";
  CHECK_THAT(refusal([&] { plan_montecarlo(mc); }), Catch::StartsWith("--seed-key: unknown key 'waves.sed'"));
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }), Catch::StartsWith("seed_key: unknown key 'waves.sed'"));
  mc.seed_key = "waves.peak_period";
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }), Catch::Contains("seed_key 'waves.peak_period' is not an integer key"));
  mc.seed_key.clear();
  mc.overrides = {"waves.seed=7"};
  CHECK_THAT(refusal([&] { plan_montecarlo(mc, python); }),
             Catch::Contains("'--set waves.seed=7' sets the seed key") && Catch::Contains("allowed: first_seed"));

  // A key given twice, whichever way: two overrides, an override and --controller, a grid axis and
  // an override or --controller, compare's list and an override of controller.name.
  auto sweep = request_of<SweepRequest>(paper51, {"simulation.duration=1", "simulation.duration=2"}, "sweep");
  CHECK_THAT(refusal([&] { plan_sweep(sweep); }),
             Catch::Contains("'simulation.duration' is given twice ('--set simulation.duration=1' and '--set "
                             "simulation.duration=2')"));
  sweep.overrides = {"controller.name=ftsmc"};
  sweep.controller = "pt-ntsmc";
  CHECK_THAT(refusal([&] { plan_sweep(sweep); }),
             Catch::Contains("('--controller pt-ntsmc' and '--set controller.name=ftsmc')"));
  sweep.overrides = {"pt-ntsmc.predefined_time=2"};
  sweep.grids = {"pt-ntsmc.predefined_time=1,3"};
  CHECK_THAT(refusal([&] { plan_sweep(sweep); }),
             Catch::Contains("'pt-ntsmc.predefined_time' is given by --grid and by '--set pt-ntsmc.predefined_time=2'"));
  sweep.overrides.clear();
  sweep.grids = {"controller.name=ftsmc,ai-ftsmc"};
  CHECK_THAT(refusal([&] { plan_sweep(sweep); }),
             Catch::Contains("'controller.name' is given by --grid and by '--controller pt-ntsmc'"));
  auto compare = request_of<CompareRequest>(paper51, {"controller.name=ftsmc"}, "compare");
  compare.controllers = {"pt-ntsmc"};
  CHECK_THAT(refusal([&] { plan_compare(compare); }), Catch::Contains("would be replaced by each controller"));
  compare.overrides.clear();
  compare.controllers = {"pt-ntsmc", "pt-ntsmc"};
  CHECK_THAT(refusal([&] { plan_compare(compare); }), Catch::Contains("--controllers: 'pt-ntsmc' is named twice"));
  // A value the key refuses is refused by the plan, before any folder: named as given.
  auto bad = request_of<SweepRequest>(paper51, {"simulation.duration=-1"}, "sweep");
  CHECK_THAT(refusal([&] { plan_sweep(bad); }), Catch::Contains("--set simulation.duration"));
}

TEST_CASE("a plan holds its config's contents: a config changed or deleted after the plan was made changes no run") {
  const fs::path dir = scratch_path("plan-config-once"), config = scratch_path("plan-config-once.ini");
  {
    std::ofstream out(config);
    out << "[simulation]\nduration = 0.3\n[output]\ntimeseries = false\n";
  }
  auto r = request_of<SweepRequest>(config.string(), {}, "sweep");
  r.grids = {"pt-ntsmc.predefined_time=1,2"};
  r.out_dir = dir.string();
  const StudyPlan plan = plan_sweep(r);
  CHECK(plan.config->text() == "[simulation]\nduration = 0.3\n[output]\ntimeseries = false\n");
  {
    std::ofstream out(config);
    out << "[simulation]\nduration = 5\n";
  }
  fs::create_directories(dir);
  CHECK(run_planned_study(plan).failed == 0);
  fs::remove(config);  // nothing reads it: a plan of the same study runs without it
  const usv::testing::CsvTable runs = read_csv_table(dir / "runs.csv");
  REQUIRE(runs.rows.size() == 2);
  CHECK(runs.cell(0, "duration") == "0.3");
  CHECK(runs.cell(1, "duration") == "0.3");
  CHECK_FALSE(fs::exists(dir / "runs" / "0" / "timeseries.csv"));
  CHECK(check_study(plan) == read_journal(journal_path(dir.string())).header.fingerprint);
}

TEST_CASE("a seed at the top of its range reaches the wave realization as that integer, exactly") {
  const long top = 9007199254740992L;  // 2^53, the largest waves.seed
  const fs::path dir = scratch_path("plan-top-seed");
  auto r = request_of<MonteCarloRequest>(paper52, {"simulation.duration=0.05"}, "montecarlo");
  r.seeds = 2;
  r.first_seed = top - 1;
  r.out_dir = dir.string();
  const StudyPlan plan = plan_montecarlo(r);
  // Run 1's seed is first + 1, an integer, and no override text carries it.
  CHECK(plan.runs.at(1).integers == std::vector<std::pair<std::string, long>>{{"waves.seed", top}});
  CHECK(plan.runs.at(1).overrides.empty());
  fs::create_directories(dir);
  REQUIRE(run_planned_study(plan).failed == 0);

  const std::string summary = (dir / "runs" / "1" / "summary.json").string();
  CHECK(read_json_file(summary).find("scenario")->find("waves.seed")->string() == "9007199254740992");
  CHECK(read_csv_table(dir / "runs.csv").cell(1, "waves.seed") == "9007199254740992");
  // The sea of that run is the sea of a run given the seed directly, and not its neighbour's.
  const auto studied = waves_of(values_from_summary(summary));
  const auto direct = waves_of(load_scenario_values(paper52, {"waves.seed=9007199254740992"}));
  const auto neighbour = waves_of(load_scenario_values(paper52, {"waves.seed=9007199254740991"}));
  const auto& a = dynamic_cast<const waves::WaveDisturbance&>(*studied).realization();
  const auto& b = dynamic_cast<const waves::WaveDisturbance&>(*direct).realization();
  const auto& c = dynamic_cast<const waves::WaveDisturbance&>(*neighbour).realization();
  CHECK(a.omega == b.omega);
  CHECK(a.phase == b.phase);
  CHECK(a.amplitude == b.amplitude);
  CHECK(a.phase != c.phase);
}
