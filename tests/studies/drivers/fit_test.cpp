#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../cli_test_support.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/fit.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

fs::path table_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch_path(name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("fit recovers the value of a key from the metrics of a run made with it") {
  // The table: IAE of the run with the initial x at -1.5; the fit searches x in [-3, 0].
  const ScenarioSource source(paper51);
  const RunRecord truth =
      execute_run(Scenario(source.resolve({"simulation.duration=0.5", "initial.eta=-1.5,-2,-pi/6"})));
  const fs::path table = table_file("fit-table.csv", "metric,dof,value\niae,x," + format_real(truth.metrics.iae[0]) +
                                                         "\niae,y," + format_real(truth.metrics.iae[1]) + "\n");
  FitRequest r;
  r.search.config = paper51;
  r.search.overrides = {"simulation.duration=0.5"};
  r.search.ranges = {"initial.eta.x=-3,0"};
  r.search.budget_runs = 24;
  r.table = table.string();
  r.profile_points = 4;
  std::vector<FitCell> cells;
  const FalsifyPlan plan = plan_fit(r, cells);
  REQUIRE(cells.size() == 2);
  const fs::path out = scratch_path("fit-out");
  prepare_output_dir(out.string(), OutputMode::fresh);
  const FitReport report = run_fit(r, plan, cells, out.string());
  release_output_dirs();
  REQUIRE(report.search.result.best);
  const FalsifyEvaluation& best = report.search.result.evaluations[*report.search.result.best];
  CHECK(std::stod(best.values[0]) == Approx(-1.5).margin(1e-3));
  CHECK(best.robustness < 1e-3);
  REQUIRE(report.best_model.size() == 2);
  CHECK(report.best_model[0] == Approx(truth.metrics.iae[0]).epsilon(1e-3));
  const CsvTable profile = read_csv_table(out / "profile.csv");
  CHECK(profile.rows.size() == 4);
  CHECK(fs::exists(out / "fit.ini"));
  CHECK(read_text(out / "fit.md").find("| iae_x |") != std::string::npos);
  fs::remove_all(out);
  fs::remove(table);
}

TEST_CASE("a fit's table is refused naming the line and what is allowed") {
  auto refused = [](const std::string& text, const std::string& says) {
    const fs::path t = table_file("fit-bad.csv", text);
    try {
      (void)read_fit_table(t.string());
      FAIL("accepted, expected: " << says);
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(says));
    }
    fs::remove(t);
  };
  refused("metric,dof,value\n", "has no row");
  refused("iae,x\n", "is not a row metric,dof,value");
  refused("iae,q,1\n", "is no metric of a run; nearest:");
  refused("iae,x,0\n", "a finite number other than 0");
  refused("iae,x,abc\n", "a finite number other than 0");
  refused("iae,x,1\niae,x,2\n", "given twice");
  CHECK(read_fit_table((table_file("fit-ok.csv", "metric,dof,value\n# a comment\nitae,psi,3.2\n")).string()).front().column ==
        "itae_psi");
}
