#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

// Four members of a short paper-5.2 run, drawing the initial x, the sea's seed and height.
std::string ensemble_args(const std::string& extra, const std::string& seed = "3") {
  return std::string("ensemble --no-figures --quiet --config ") + USVTRACK_SOURCE_DIR +
         "/configs/paper-5.2.ini --members 4 --design lhs --seed " + seed +
         " --vary 'initial.eta.x ~ uniform(-3, 3)' --vary 'waves.seed ~ integer(1, 1000000)'"
         " --vary 'waves.significant_height ~ uniform(0.01, 0.04)' --set simulation.duration=0.3 " +
         extra;
}

}  // namespace

TEST_CASE("an ensemble's members draw their keys, listed in runs.csv, the same for any number of jobs") {
  const auto one = scratch_path("ensemble-jobs-1");
  const auto two = scratch_path("ensemble-jobs-2");
  const auto r1 = run_cli(ensemble_args("--controller pt-ntsmc --jobs 1 --out " + one.string()));
  REQUIRE(r1.status == 0);
  const auto r2 = run_cli(ensemble_args("--controller pt-ntsmc --jobs 2 --out " + two.string()));
  REQUIRE(r2.status == 0);
  CHECK(read_text(one / "runs.csv") == read_text(two / "runs.csv"));
  CHECK(read_text(one / "statistics.csv") == read_text(two / "statistics.csv"));

  const CsvTable runs = read_csv_table(one / "runs.csv");
  REQUIRE(runs.rows.size() == 4);
  CHECK(runs.header[1] == "member");
  CHECK(runs.header[2] == "initial.eta.x");
  CHECK(runs.header[3] == "waves.seed");
  CHECK(runs.header[4] == "waves.significant_height");
  // A Latin hypercube of 4: one member in each quarter of [-3, 3].
  std::set<int> quarters;
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(runs.cell(i, "status") == "completed");
    const double x = runs.number(i, "initial.eta.x");
    quarters.insert(static_cast<int>((x + 3.0) / 1.5));
    CHECK(runs.number(i, "waves.significant_height") >= 0.01);
  }
  CHECK(quarters.size() == 4);
  // The run used what it drew.
  const std::string summary = read_text(one / "runs/2/summary.json");
  CHECK_THAT(summary, Catch::Contains("\"waves.seed\": \"" + runs.cell(2, "waves.seed") + "\""));
  CHECK(fs::exists(one / "statistics.md"));
  CHECK_FALSE(fs::exists(one / "comparison.csv"));

  // Another study seed draws other members.
  const auto other = scratch_path("ensemble-seed-4");
  REQUIRE(run_cli(ensemble_args("--controller pt-ntsmc --out " + other.string(), "4")).status == 0);
  CHECK(read_csv_table(other / "runs.csv").cell(0, "initial.eta.x") != runs.cell(0, "initial.eta.x"));
}

TEST_CASE("a paired comparison runs every controller on each member's same draws and judges the claim") {
  const auto out = scratch_path("ensemble-paired");
  const auto r = run_cli(ensemble_args("--controllers 'pt-ntsmc,ftsmc[anti_windup=conditional]' --jobs 2"
                                       " --claim 'pt-ntsmc reduces iae_x by at least 10%' --out " + out.string()));
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("claim 'pt-ntsmc reduces iae_x by at least 10%': "));
  const CsvTable runs = read_csv_table(out / "runs.csv");
  REQUIRE(runs.rows.size() == 8);
  CHECK(runs.header[2] == "variant");
  for (std::size_t m = 0; m < 4; ++m) {
    CHECK(runs.cell(2 * m, "variant") == "pt-ntsmc");
    CHECK(runs.cell(2 * m + 1, "variant") == "ftsmc[anti_windup=conditional]");
    CHECK(runs.cell(2 * m + 1, "controller") == "ftsmc");
    for (const char* drawn : {"member", "initial.eta.x", "waves.seed", "waves.significant_height"})
      CHECK(runs.cell(2 * m, drawn) == runs.cell(2 * m + 1, drawn));
  }
  CHECK(fs::exists(out / "runs/0/pt-ntsmc/summary.json"));
  const CsvTable comparison = read_csv_table(out / "comparison.csv");
  bool found = false;
  for (std::size_t i = 0; i < comparison.rows.size(); ++i) {
    if (comparison.cell(i, "metric") != "iae_x") continue;
    found = true;
    CHECK(comparison.cell(i, "a") == "pt-ntsmc");
    CHECK(comparison.cell(i, "b") == "ftsmc[anti_windup=conditional]");
    CHECK(comparison.number(i, "pairs") == 4);
    CHECK(comparison.number(i, "difference_low") <= comparison.number(i, "difference_mean"));
    CHECK(comparison.number(i, "win_low") <= comparison.number(i, "win_rate"));
  }
  CHECK(found);
  const CsvTable claims = read_csv_table(out / "claims.csv");
  REQUIRE(claims.rows.size() == 1);
  CHECK(claims.cell(0, "b") == "ftsmc[anti_windup=conditional]");
  CHECK_THAT(claims.cell(0, "verdict"), Catch::Matches("holds|violated|inconclusive"));
  const CsvTable stats = read_csv_table(out / "statistics.csv");
  CHECK(stats.header[0] == "variant");

  // --resume after a run's folder went away runs it again and writes the same tables.
  const std::string before = read_text(out / "runs.csv");
  fs::remove_all(out / "runs/2/pt-ntsmc");
  const auto resumed = run_cli(ensemble_args("--controllers 'pt-ntsmc,ftsmc[anti_windup=conditional]' --jobs 2"
                                             " --claim 'pt-ntsmc reduces iae_x by at least 10%' --resume --out " +
                                             out.string()));
  REQUIRE(resumed.status == 0);
  CHECK(fs::exists(out / "runs/2/pt-ntsmc/summary.json"));
  CHECK(read_text(out / "runs.csv") == before);
}

TEST_CASE("an ensemble reads its draws from the config's [ensemble] section") {
  const auto dir = scratch_path("ensemble-section");
  fs::create_directories(dir);
  {
    std::ofstream config(dir / "study.ini");
    config << "[simulation]\nduration = 0.2\n\n[ensemble]\n# drawn\ninitial.eta.y ~ uniform(-4, -1)   ; comment\n"
              "\n[controller]\nname = pt-ntsmc\n";
  }
  const auto out = dir / "out";
  const auto r = run_cli("ensemble --no-figures --quiet --config " + (dir / "study.ini").string() +
                         " --members 2 --design sobol --out " + out.string());
  REQUIRE(r.status == 0);
  const CsvTable runs = read_csv_table(out / "runs.csv");
  REQUIRE(runs.rows.size() == 2);
  CHECK(runs.header[2] == "initial.eta.y");
  CHECK(runs.cell(0, "controller") == "pt-ntsmc");
  CHECK(runs.number(1, "initial.eta.y") <= -1.0);

  // A bad line there is named by its line, and nothing is written.
  {
    std::ofstream config(dir / "bad.ini");
    config << "[ensemble]\n\ninitial.eta.y ~ uniform(-1, -4)\n";
  }
  const auto bad = run_cli("ensemble --no-figures --config " + (dir / "bad.ini").string() + " --members 2 --out " +
                           (dir / "bad").string());
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("bad.ini:3") && Catch::Contains("LOW < HIGH") && Catch::Contains("allowed"));
  CHECK_FALSE(fs::exists(dir / "bad"));
}

TEST_CASE("an ensemble refuses what cannot make one, naming the option, and writes nothing") {
  const auto out = scratch_path("ensemble-refused");
  const auto refused = [&](const std::string& args, const std::string& what) {
    const auto r = run_cli(std::string("ensemble --no-figures --config ") + USVTRACK_SOURCE_DIR +
                           "/configs/paper-5.2.ini " + args + " --out " + out.string());
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(what));
    CHECK_FALSE(fs::exists(out));
  };
  refused("--members 0 --vary 'waves.seed ~ sequence(1)'", "--members 0");
  refused("--members 2", "draws at least one key");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --seed -1", "--seed -1");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --vary 'waves.seed ~ integer(1, 9)'", "drawn twice");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --set waves.seed=4", "drawn by --vary");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --design grid", "--design 'grid'");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --claim 'pt-ntsmc reduces iae_x by at least 1%'",
          "a claim compares controllers");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --controller ftsmc --controllers pt-ntsmc,ftsmc",
          "exclude each other");
  refused("--members 2 --vary 'waves.seed ~ sequence(1)' --controllers pt-ntsmc,ftsmc"
          " --claim 'pt-ntsmc reduces iae_x by at least 1% against smc'",
          "'smc' is not among the controllers");
  refused("--members 2 --vary 'ftsmc.anti_windup_gain ~ uniform(1, 3)'"
          " --controllers 'pt-ntsmc,ftsmc[anti_windup=back_calculation,anti_windup_gain=2]'",
          "drawn by --vary 'ftsmc.anti_windup_gain ~ uniform(1, 3)' and set by the controller");
  refused("--members 2 --vary 'sinusoid.amplitude ~ uniform(1, 3)'", "acts on no run of the ensemble");
  // A value the key refuses, drawn for some member, is named with its draw before anything runs.
  refused("--members 2 --design lhs --vary 'waves.spectrum ~ choice(ittc, nosuch)'",
          "--vary 'waves.spectrum ~ choice(ittc, nosuch)'");
  refused("--members 2 --design lhs --vary 'waves.spectrum ~ choice(ittc, nosuch)'", "'nosuch'");
  refused("--members 2 --design lhs --vary 'waves.spectrum ~ choice(ittc, nosuch)'", "ensemble member ");
  // A 3-vector's bounds hold for each component drawn.
  refused("--members 3 --vary 'saturation.limits.X ~ uniform(-5, 5)'", "reaches -5");
}

TEST_CASE("a drawn key of one controller acts on that controller's runs of a paired comparison alone") {
  const auto out = scratch_path("ensemble-own-gain");
  const auto r = run_cli(std::string("ensemble --no-figures --quiet --config ") + USVTRACK_SOURCE_DIR +
                         "/configs/paper-5.2.ini --members 2 --vary 'pt-ntsmc.predefined_time ~ uniform(1, 3)'"
                         " --controllers pt-ntsmc,ftsmc --set simulation.duration=0.2 --out " + out.string());
  REQUIRE(r.status == 0);
  const CsvTable runs = read_csv_table(out / "runs.csv");
  const std::string drawn = runs.cell(0, "pt-ntsmc.predefined_time");
  CHECK(runs.cell(1, "pt-ntsmc.predefined_time") == drawn);  // the member's draw, on both rows
  CHECK_THAT(read_text(out / "runs/0/pt-ntsmc/summary.json"),
             Catch::Contains("\"pt-ntsmc.predefined_time\": \"" + drawn + "\""));
  // The FTSMC run has no key of PT-NTSMC set: it runs as the config has it.
  CHECK_THAT(read_text(out / "runs/0/ftsmc/summary.json"), !Catch::Contains(drawn));
}

TEST_CASE("ensemble --strict exits with status 3 when a claim is violated, its tables written all the same") {
  const auto out = scratch_path("ensemble-strict");
  const std::string args = std::string("ensemble --no-figures --quiet --config ") + USVTRACK_SOURCE_DIR +
                           "/configs/paper-5.2.ini --members 3 --vary 'waves.seed ~ sequence(1)'"
                           " --controllers pt-ntsmc,ftsmc --set simulation.duration=0.2 --strict";
  const auto violated = run_cli(args + " --claim 'pt-ntsmc reduces iae_x by at least 90%' --out " + out.string());
  CHECK(violated.status == 3);
  CHECK_THAT(violated.output, Catch::Contains("--strict: 1 of 1 claims are violated"));
  CHECK(read_csv_table(out / "claims.csv").cell(0, "verdict") == "violated");
  // A claim that holds (ftsmc's IAE_x is not 90% above pt-ntsmc's): status 0.
  const auto held = run_cli(args + " --claim 'pt-ntsmc reduces iae_x by at least -90%' --force --out " + out.string());
  CHECK(held.status == 0);
  CHECK(read_csv_table(out / "claims.csv").cell(0, "verdict") == "holds");
}
