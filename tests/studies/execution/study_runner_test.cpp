#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/grid.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using usv::testing::read_text;
using usv::testing::scratch_path;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";
const std::vector<std::string> no_series{"output.timeseries=false"};

StudyOptions quiet_options(unsigned jobs) {
  StudyOptions options;
  options.jobs = jobs;
  options.progress.quiet = true;
  options.label = "sweep";
  return options;
}

}  // namespace

TEST_CASE("a study hands its rows over in run order when a later run finishes first") {
  // Run 0 simulates 1000 s (about 0.6 s of CPU), the other eight 0.1 s (a few ms each): on two
  // workers they all finish before it, with a margin that a loaded machine does not erase (with
  // 100 s, 60 ms against about 20 ms, the order flipped once under a parallel build).
  const fs::path dir = scratch_path("runner-order");
  fs::create_directories(dir);
  const StudyRuns runs = StudyRuns::grid(parse_grids({"simulation.duration=1000,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1"},
                                                     scenario_schema()));
  std::vector<std::size_t> order;
  std::vector<std::string> labels;
  const StudyTally tally =
      execute_study(paper51, no_series, runs, dir.string(), quiet_options(2),
                    [&](std::size_t i, const StudyRunSpec& spec, const StudyRunResult& result) {
                      order.push_back(i);
                      labels.push_back(spec.label);
                      CHECK(result.status == RunStatus::completed);
                      CHECK(result.t_final == (i == 0 ? 1000.0 : 0.1));
                    });
  CHECK(tally.runs == 9);
  CHECK(tally.failed == 0);
  CHECK(order == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(labels == std::vector<std::string>{"0", "1", "2", "3", "4", "5", "6", "7", "8"});
  // The journal holds the completion order, and run 0 did finish last: the rows were reordered.
  const std::string journal = read_text(journal_path(dir.string()));
  const auto last_record = journal.rfind("\nrun\t");
  REQUIRE(last_record != std::string::npos);
  CHECK(journal.compare(last_record, 8, "\nrun\t0\t0") == 0);
}

TEST_CASE("a table that cannot be written stops the study, and the error reaches the caller") {
  const fs::path dir = scratch_path("runner-sink-failure");
  fs::create_directories(dir);
  const StudyRuns runs = StudyRuns::grid(parse_grids({"solver.max_steps=100000..100019"}, scenario_schema()));
  std::size_t rows = 0;
  try {
    execute_study(paper51, {"output.timeseries=false", "simulation.duration=0.1"}, runs, dir.string(),
                  quiet_options(1), [&](std::size_t i, const StudyRunSpec&, const StudyRunResult&) {
                    ++rows;
                    if (i == 2) throw ConfigError("writing 'runs.csv.tmp' failed (disk full?)");
                  });
    FAIL("the sink's error was not passed on");
  } catch (const ConfigError& e) {
    CHECK_THAT(e.what(), Catch::Contains("disk full"));
  }
  CHECK(rows == 3);
  // No run started after the failure; the runs that finished are journaled for --resume.
  const JournalContents journal = read_journal(journal_path(dir.string()));
  CHECK(journal.finished.size() == 3);
}

TEST_CASE("a listed study keeps every spec and result in run order") {
  std::vector<StudyRunSpec> specs(3);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].label = "case " + std::to_string(i);
    specs[i].overrides = {"simulation.duration=" + std::to_string(0.1 * static_cast<double>(i + 1))};
  }
  const StudyOutcome outcome = collect_study(paper51, no_series, specs, "", quiet_options(2));
  REQUIRE(outcome.results.size() == 3);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    CHECK(outcome.runs[i].label == specs[i].label);
    CHECK(outcome.results[i].t_final == Approx(0.1 * static_cast<double>(i + 1)).epsilon(1e-12));
  }
}
