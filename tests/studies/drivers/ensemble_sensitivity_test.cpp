// An ensemble of Saltelli's design writes the Sobol indices of its metrics (studies/drivers/ensemble_sensitivity.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/drivers/ensemble_sensitivity.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

std::string saltelli_args(const std::string& vary, const std::string& out) {
  return std::string("ensemble --no-figures --quiet --config ") + USVTRACK_SOURCE_DIR +
         "/configs/paper-5.2.ini --controller pt-ntsmc --design saltelli --members 8 --seed 5 " + vary +
         " --set simulation.duration=0.3 --out " + out;
}

}  // namespace

TEST_CASE("a Saltelli ensemble runs A, B and each mix per base point and writes every key's Sobol indices") {
  const auto out = scratch_path("ensemble-saltelli");
  const auto r = run_cli(saltelli_args(
      "--vary 'initial.eta.x ~ uniform(-3, 3)' --vary 'waves.significant_height ~ uniform(0.01, 0.04)'", out.string()));
  REQUIRE(r.status == 0);
  const CsvTable runs = read_csv_table(out / "runs.csv");
  REQUIRE(runs.rows.size() == 32);  // 8 base points x (2 keys + 2)
  for (std::size_t j = 0; j < 8; ++j) {
    const std::size_t a = 4 * j, b = a + 1;
    // A_B^1 takes x from B and the height from A; A_B^2 the other way round.
    CHECK(runs.cell(a + 2, "initial.eta.x") == runs.cell(b, "initial.eta.x"));
    CHECK(runs.cell(a + 2, "waves.significant_height") == runs.cell(a, "waves.significant_height"));
    CHECK(runs.cell(a + 3, "initial.eta.x") == runs.cell(a, "initial.eta.x"));
    CHECK(runs.cell(a + 3, "waves.significant_height") == runs.cell(b, "waves.significant_height"));
    CHECK(runs.cell(a, "initial.eta.x") != runs.cell(b, "initial.eta.x"));
  }
  const CsvTable s = read_csv_table(out / "sensitivity.csv");
  CHECK(s.header == usv::sensitivity_columns());
  REQUIRE(s.rows.size() >= 2);
  bool found = false, found_height = false;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    CHECK(s.cell(i, "variant") == "pt-ntsmc");
    CHECK(s.number(i, "base_points") == 8);
    CHECK((s.cell(i, "key") == "initial.eta.x" || s.cell(i, "key") == "waves.significant_height"));
    if (s.cell(i, "metric") != "iae_x") continue;
    CHECK(s.number(i, "points") == 8);
    CHECK(s.number(i, "total_low") <= s.number(i, "total"));
    CHECK(s.number(i, "total_high") >= s.number(i, "total"));
    CHECK(s.cell(i, "interval_method") == "percentile");
    CHECK(s.number(i, "resamples") == 2000);
    // Over 0.3 s the sea has not moved the vessel: iae_x is the initial x error's alone.
    if (s.cell(i, "key") == "initial.eta.x") {
      found = true;
      CHECK(s.number(i, "total") > 0.2);
    } else {
      found_height = true;
      CHECK(std::abs(s.number(i, "total")) < 0.01);
      CHECK(std::abs(s.number(i, "first")) < 0.01);
    }
  }
  CHECK(found_height);
  CHECK(found);
  CHECK_THAT(read_text(out / "sensitivity.md"), Catch::Contains("| iae_x | initial.eta.x | 8 |"));
  CHECK_THAT(read_text(out / "statistics.md"), Catch::Contains("saltelli design (8 base points)"));
}

TEST_CASE("a Saltelli ensemble refuses a sequence draw, which would differ between a point and its mixes") {
  const auto out = scratch_path("ensemble-saltelli-sequence");
  const auto r = run_cli(saltelli_args("--vary 'initial.eta.x ~ uniform(-3, 3)' --vary 'waves.seed ~ sequence(1)'",
                                       out.string()));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("waves.seed") && Catch::Contains("saltelli") && Catch::Contains("integer(FIRST, LAST)"));
  CHECK_FALSE(fs::exists(out / "runs.csv"));
}
