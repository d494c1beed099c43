#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

// A plan like configs/reproduce.ini, on a short copy of paper-5.1.ini, with a study whose
// config is missing and one whose controller is not registered.
fs::path write_small_plan(const fs::path& folder) {
  fs::create_directories(folder);
  fs::copy_file(fs::path(USVTRACK_SOURCE_DIR) / "configs/paper-5.1.ini", folder / "paper-5.1.ini");
  std::ofstream plan(folder / "plan.ini");
  plan << "[reproduce]\nstudies = table, cases, missing-config, missing-controller\n\n"
          "[table]\ntitle = Table 2\nkind = compare\nconfig = paper-5.1.ini\n"
          "controllers = pt-ntsmc, not-yet-written\ntable.iae = 2\ntable.itae = 3\n"
          "paper.iae.pt-ntsmc = 0.4090, 0.6701, 0.2006\npaper.itae.pt-ntsmc = 0.1078, 0.1690, 0.1444\n"
          "figures = 4:trajectory, 5:errors\n\n"
          "[cases]\ntitle = Cases 1, 6, 7\nkind = sweep\nconfig = paper-5.1.ini\ncontroller = pt-ntsmc\n"
          "set.simulation.duration = 5\ngrid = pt-ntsmc.predefined_time = 1;2;3\ncases = 1, 6, 7\n"
          "figures = 12:errors\n\n"
          "[missing-config]\nkind = compare\nconfig = paper-9.9.ini\ncontrollers = pt-ntsmc\n\n"
          "[missing-controller]\nkind = sweep\nconfig = paper-5.1.ini\ncontroller = not-yet-written\n"
          "grid = initial.eta = -1,-2,0\n";
  return folder / "plan.ini";
}

}  // namespace

TEST_CASE("reproduce places our numbers beside the paper's and reports the studies it could not run") {
  const auto work = scratch_path("reproduce-small");
  const fs::path plan = write_small_plan(work / "plan");
  const fs::path out = work / "out";
  const auto r = run_cli("reproduce --plan " + plan.string() + " --no-figures --quiet --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);  // missing pieces are reported, not failures
  const std::string report = read_text(out / "REPORT.md");
  // Table 2's row: the paper's number, then ours (0.408...), then the difference.
  CHECK_THAT(report, Catch::Contains("| PT-NTSMC | 0.4090 | 0.408"));
  CHECK_THAT(report, Catch::Contains("Table 3: ITAE"));
  CHECK_THAT(report, Catch::Contains("not-yet-written") && Catch::Contains("not registered"));
  CHECK_THAT(report, Catch::Contains("paper-9.9.ini does not exist"));
  // Cases 1, 6, 7 with their T and our convergence times against it.
  CHECK_THAT(report, Catch::Contains("| 6 | `2` | 2.0 |") && Catch::Contains("| 7 | `3` | 3.0 |"));
  CHECK_THAT(report, Catch::Contains("not drawn (--no-figures)"));
  CHECK(fs::exists(out / "table" / "pt-ntsmc" / "timeseries.csv"));
  CHECK(fs::exists(out / "cases" / "runs.csv"));

  const auto strict = run_cli("reproduce --plan " + plan.string() + " --no-figures --quiet --strict --force --out " +
                              out.string());
  CHECK(strict.status == 1);
}

TEST_CASE("reproduce refuses a malformed plan before it writes anything") {
  const auto work = scratch_path("reproduce-bad-plan");
  fs::create_directories(work);
  std::ofstream(work / "plan.ini") << "[reproduce]\nstudies = a\n\n[a]\nkind = table\nconfig = x.ini\n"
                                      "controllers = pt-ntsmc\n";
  const auto r = run_cli("reproduce --plan " + (work / "plan.ini").string() + " --out " + (work / "out").string());
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("kind 'table'") && Catch::Contains("compare, sweep"));
  CHECK_FALSE(fs::exists(work / "out"));
}

TEST_CASE("reproduce refuses a planned study whose name is not a name, since it names a folder") {
  const auto work = scratch_path("reproduce-bad-study-name");
  fs::create_directories(work);
  for (const std::string name : {"../escape", "a/b", ".hidden", "x.y", "-x"}) {
    INFO(name);
    std::ofstream(work / "plan.ini") << "[reproduce]\nstudies = " << name << "\n";
    const auto r = run_cli("reproduce --plan " + (work / "plan.ini").string() + " --out " + (work / "out").string());
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("study name '" + name + "' is not allowed") &&
                             Catch::Contains("allowed: 1 to 64 characters"));
    CHECK_FALSE(fs::exists(work / "out"));
    CHECK_FALSE(fs::exists(work / "escape"));
  }
}

TEST_CASE("the shipped plan lists every study of section 5 with the paper's numbers") {
  const std::string plan = read_text(fs::path(USVTRACK_SOURCE_DIR) / "configs/reproduce.ini");
  for (const char* expected : {"paper.iae.pt-ntsmc = 0.4090, 0.6701, 0.2006", "paper.itae.ftsmc = 0.3403, 0.6218, 0.1893",
                               "paper.iae.adaptive-pt-ntsmc = 1.8384, 2.1783, 0.6897",
                               "paper.itae.ftsmc = 9.0765, 13.1650, 6.0839", "pt-ntsmc.predefined_time = 1;2;3;4;5",
                               "cases = 1, 6, 7, 8, 9", "20:adaptive"})
    CHECK_THAT(plan, Catch::Contains(expected));
}
