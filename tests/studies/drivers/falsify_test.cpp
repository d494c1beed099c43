#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../cli_test_support.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/claims/claim_run.hpp"
#include "usvtrack/studies/drivers/falsify.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

// A claim whose robustness is 2 - x(t0) = 2 - initial.eta.x: least at the range's upper bound.
FalsifyRequest monotone_request(long budget) {
  FalsifyRequest r;
  r.config = paper51;
  r.overrides = {"simulation.duration=0.2"};
  r.claim = {"start", "always[0, 0] x <= 2", "--claim"};
  r.ranges = {"initial.eta.x=-3,4", "initial.eta.y ~ uniform(-3, 1)"};
  r.budget_runs = budget;
  r.initial = 4;
  return r;
}

FalsifyResult search_into(const FalsifyRequest& r, const fs::path& out) {
  prepare_output_dir(out.string(), r.resume ? OutputMode::resume : OutputMode::fresh);
  FalsifyResult result = run_falsify(plan_falsify(r), out.string());
  release_output_dirs();
  return result;
}

}  // namespace

TEST_CASE("falsify finds the least robustness at the range bound where a monotone claim is weakest") {
  const fs::path out = scratch_path("falsify-monotone");
  const FalsifyResult result = search_into(monotone_request(30), out);
  REQUIRE(result.best);
  const FalsifyEvaluation& best = result.evaluations[*result.best];
  CHECK(best.robustness == Approx(-2.0).margin(1e-6));
  CHECK(std::stod(best.values[0]) == Approx(4.0).margin(1e-6));
  CHECK(result.violated);
  CHECK(result.evaluations.size() <= 30);
  const CsvTable evaluations = read_csv_table(out / "evaluations.csv");
  REQUIRE(evaluations.rows.size() == result.evaluations.size());
  // The least robustness so far never rises.
  for (std::size_t i = 1; i < evaluations.rows.size(); ++i)
    CHECK(evaluations.number(i, "best_robustness") <= evaluations.number(i - 1, "best_robustness"));
  CHECK(evaluations.number(evaluations.rows.size() - 1, "best_robustness") == best.robustness);
  CHECK(fs::exists(out / "counterexample.ini"));
  CHECK(read_text(out / "falsify.md").find("Violated") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("falsify stops at the first violation when asked, and says when it found none") {
  const fs::path out = scratch_path("falsify-stop");
  FalsifyRequest r = monotone_request(30);
  r.stop_at_violation = true;
  r.initial = 0;  // the optimiser's runs alone: it stops at the first violating one
  const FalsifyResult stopped = search_into(r, out);
  CHECK(stopped.stopped_by == "violation found");
  REQUIRE(stopped.evaluations.size() < 30);
  CHECK(stopped.evaluations.back().robustness < 0.0);
  for (std::size_t i = 0; i + 1 < stopped.evaluations.size(); ++i) CHECK(stopped.evaluations[i].robustness >= 0.0);
  fs::remove_all(out);

  r = monotone_request(6);
  r.claim.formula = "always[0, 0] x <= 10";  // holds everywhere in the box
  const FalsifyResult none = search_into(r, out);
  CHECK_FALSE(none.violated);
  CHECK(none.evaluations.size() == 6);
  CHECK(none.brief.find("No violation found in 6 runs") != std::string::npos);
  CHECK(none.brief.find("proves nothing") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("the counterexample config reproduces the search's robustness with usvtrack run") {
  const fs::path out = scratch_path("falsify-reproduce");
  FalsifyRequest r = monotone_request(8);
  r.claim = {"settled_x", "always[0.1, t_end] abs(e_x) <= 0.5", "--claim"};
  const FalsifyResult result = search_into(r, out);
  REQUIRE(result.best);
  const fs::path run = scratch_path("falsify-reproduce-run");
  const CliResult ran = run_cli("run --config " + (out / "counterexample.ini").string() + " --out " + run.string());
  REQUIRE(ran.status == 0);
  const ScenarioSource source((out / "counterexample.ini").string());
  REQUIRE(source.claims().size() == 1);
  const Scenario scenario(source.resolve({}));
  const CheckedFormulaClaim claim =
      check_run_claim(scenario, {source.claims()[0].name, source.claims()[0].formula, "counterexample.ini"});
  const Robustness again = timeseries_claim_robustness((run / "timeseries.csv").string(), scenario, claim);
  CHECK(std::abs(again.value - result.evaluations[*result.best].robustness) <= 1e-6);
  fs::remove_all(out);
  fs::remove_all(run);
}

TEST_CASE("falsify refuses bad input naming what is allowed") {
  auto refused = [](FalsifyRequest r, const std::string& says) {
    try {
      (void)plan_falsify(r);
      FAIL("accepted, expected: " << says);
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains(says));
    }
  };
  FalsifyRequest r = monotone_request(10);
  r.ranges = {"initial.eta.q=-1,1"};
  refused(r, "no component 'q'");
  r.ranges = {"simulation.durashun=1,2"};
  refused(r, "unknown key");
  r.ranges = {"initial.eta.x=3,-3"};
  refused(r, "LOW < HIGH");
  r.ranges = {"initial.eta.x=1,1"};
  refused(r, "LOW < HIGH");
  r.ranges = {"initial.eta.x=,1"};
  refused(r, "allowed: KEY=LOW,HIGH");
  r.ranges = {"initial.eta.x ~ normal(0, 1)"};
  refused(r, "a search range is an interval");
  r.ranges = {};
  refused(r, "no key to search");
  r = monotone_request(0);
  refused(r, "no budget; allowed: --budget-runs N");
  r = monotone_request(-3);
  refused(r, "allowed: 1 or more runs");
  r = monotone_request(10);
  r.budget_seconds = -1;
  refused(r, "allowed: a number of seconds above 0");
  r = monotone_request(3);
  refused(r, "is more than --budget-runs");
  r = monotone_request(10);
  r.map_keys = {"initial.eta.x", "waves.seed"};
  refused(r, "allowed: initial.eta.x, initial.eta.y");
  r = monotone_request(10);
  r.claim.formula = "always x_q <= 1";
  refused(r, "unknown signal 'x_q'");
}

TEST_CASE("a resumed search gives what an uninterrupted one gives, and --jobs does not change it") {
  const fs::path whole = scratch_path("falsify-whole"), cut = scratch_path("falsify-cut"), two = scratch_path("falsify-two");
  FalsifyRequest r = monotone_request(12);
  r.claim = {"settled_x", "always[0.1, t_end] abs(e_x) <= 0.5", "--claim"};
  (void)search_into(r, whole);
  FalsifyRequest parallel = r;
  parallel.jobs = 2;
  (void)search_into(parallel, two);
  CHECK(read_text(two / "evaluations.csv") == read_text(whole / "evaluations.csv"));
  CHECK(read_text(two / "counterexample.ini") == read_text(whole / "counterexample.ini"));

  // An interruption after 7 evaluations, the last line cut by a kill.
  (void)search_into(r, cut);
  const std::string text = read_text(cut / "evaluations.csv");
  std::size_t at = 0;
  for (int lines = 0; lines < 8; ++lines) at = text.find('\n', at) + 1;
  std::ofstream(cut / "evaluations.csv", std::ios::trunc) << text.substr(0, at) << text.substr(at, 9);
  for (const char* f : {"falsify.json", "falsify.md", "counterexample.ini"}) fs::remove(cut / f);
  FalsifyRequest again = r;
  again.resume = true;
  const FalsifyResult resumed = search_into(again, cut);
  CHECK(resumed.replayed == 7);
  for (const char* f : {"evaluations.csv", "counterexample.ini", "search.json"})
    CHECK(read_text(cut / f) == read_text(whole / f));

  // A journal of another search is refused.
  FalsifyRequest other = again;
  other.seed = 2;
  CHECK_THROWS_AS(search_into(other, cut), ConfigError);
  release_output_dirs();
  for (const auto& p : {whole, cut, two}) fs::remove_all(p);
}

TEST_CASE("usvtrack falsify and fit refuse bad input with exit status 2 and write nothing") {
  const fs::path out = scratch_path("falsify-cli-bad");
  const std::string base = "--config " + paper51 + " --set simulation.duration=0.2 --out " + out.string();
  for (const std::string& args :
       {"falsify " + base + " --claim 'c=always x <= 1' --range 'initial.eta.w=-1,1' --budget-runs 4",
        "falsify " + base + " --claim 'c=always x <= 1' --range 'initial.eta.x=1,-1' --budget-runs 4",
        "falsify " + base + " --claim 'c=always x <= 1' --range 'initial.eta.x=-1,1'",
        "falsify " + base + " --claim 'c=always x <= 1' --range 'initial.eta.x=-1,1' --budget-runs 4 --map initial.eta.x",
        "fit " + base + " --range 'initial.eta.x=-1,1' --budget-runs 4 --table /nonexistent.csv"}) {
    const CliResult r = run_cli(args);
    CHECK(r.status == 2);
    CHECK(r.output.find("allowed") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}
