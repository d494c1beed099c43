#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/claims/formula_claims.hpp"
#include "usvtrack/studies/claims/verify.hpp"
#include "usvtrack/studies/setup/plugin_loader.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

Scenario pd_scenario(const std::string& duration = "2") {
  load_plugins({USVTRACK_TEST_PD_PLUGIN});
  return Scenario(load_scenario_values(paper51, {"controller.name=pd", "simulation.duration=" + duration}));
}

VerifyOptions with_claims(std::vector<FormulaClaimSpec> claims, int confirm = 0) {
  VerifyOptions o;
  o.figures = false;
  o.confirmation_levels = confirm;
  o.claims = std::move(claims);
  return o;
}

const ClaimResult* find(const std::vector<ClaimResult>& claims, const std::string& name) {
  for (const auto& c : claims)
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<double> column(const VerifyRunResult& r, const std::string& name) {
  for (std::size_t c = 0; c < r.columns.size(); ++c)
    if (r.columns[c].name == name) return r.values[c];
  FAIL("no column " << name);
  return {};
}

}  // namespace

TEST_CASE("A law without the manifold is verified on its own claims and the user's, not on section 4's") {
  const Scenario scenario = pd_scenario();
  const VerifyRunResult r = verify_run(scenario, "", with_claims({{"bounded", "always abs(e_x) <= 100", "--claim"}}));
  CHECK_FALSE(r.plan.section4);
  CHECK_FALSE(find(r.claims, "theorem1.sliding_mode"));
  REQUIRE(find(r.claims, "pd_settles"));         // declared by the plugin (Controller::claims)
  REQUIRE(find(r.claims, "pd_actuators_withhold"));
  CHECK_THAT(find(r.claims, "pd_settles")->statement, Catch::Contains("controller 'pd'"));
  const ClaimResult* bounded = find(r.claims, "bounded");
  REQUIRE(bounded);
  // The margin is 100 - max |e_x| over the recorded samples, in metres, at the worst sample.
  const std::vector<double> e_x = column(r, "e_x"), t = column(r, "t");
  const auto worst = std::max_element(e_x.begin(), e_x.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  CHECK(bounded->verdict == Verdict::holds);
  CHECK(bounded->margin == Approx(100.0 - std::abs(*worst)));
  CHECK(bounded->margin_unit == "m");
  REQUIRE(bounded->time);
  CHECK(*bounded->time == t[worst - e_x.begin()]);
  CHECK_THAT(r.plan.applies, Catch::Contains("not the claims of section 4") && Catch::Contains("1 claim given by the user") &&
                                 Catch::Contains("2 claims the law declares"));
}

TEST_CASE("A violated formula claim goes through the confirmation at tighter settings like the paper's") {
  const Scenario scenario = pd_scenario("1");
  const VerifyRunResult r = verify_run(scenario, "", with_claims({{"exact", "always abs(e_x) <= 1e-9", "--claim"}}, 2));
  const ClaimResult* exact = find(r.claims, "exact");
  REQUIRE(exact);
  CHECK(exact->verdict == Verdict::violated);  // the initial error is the method's, not the numerics'
  REQUIRE(exact->confirmation);
  CHECK(exact->confirmation->conclusion == "confirmed");
  REQUIRE(exact->confirmation->runs.size() == 3);
  for (const auto& run : exact->confirmation->runs) {
    REQUIRE(run.verdict);  // each tighter run judged the formula again
    CHECK(*run.verdict == Verdict::violated);
    CHECK(run.excess == Approx(-exact->margin).epsilon(1e-3));
  }
}

TEST_CASE("On a law with the manifold formula claims read section 4's columns and leave the paper's verdicts as they were") {
  const Scenario scenario(load_scenario_values(paper51, {"controller.name=pt-ntsmc", "simulation.duration=2"}));
  const VerifyRunResult plain = verify_run(scenario, "", with_claims({}));
  const VerifyRunResult with = verify_run(
      scenario, "", with_claims({{"v1_bounded", "always V1 <= 1e6", "--claim"},
                                 {"in_layer_after_T", "always[T, t_end] s_abs_max <= layer_h", "--claim"}}));
  CHECK(with.plan.section4);
  REQUIRE(with.claims.size() == plain.claims.size() + 2);
  for (std::size_t i = 0; i < plain.claims.size(); ++i) {
    CHECK(with.claims[i].name == plain.claims[i].name);
    CHECK(with.claims[i].verdict == plain.claims[i].verdict);
  }
  CHECK(find(with.claims, "v1_bounded")->verdict == Verdict::holds);
  // Theorem 1 holds in this run (s inside the layer), so the formula on the same columns holds too
  CHECK(verdict_holds(find(with.claims, "theorem1.sliding_mode")->verdict) ==
        verdict_holds(find(with.claims, "in_layer_after_T")->verdict));
}

TEST_CASE("Formula claims are checked before the run: unknown names, a reused name and no claims at all are refused") {
  const Scenario scenario = pd_scenario();
  CHECK_THROWS_WITH(plan_verify(scenario, with_claims({{"c", "always abs(e_z) <= 1", "--claim"}})),
                    Catch::Contains("--claim: claim 'c'") && Catch::Contains("unknown signal 'e_z'") &&
                        Catch::Contains("nearest: e_x, e_y"));
  CHECK_THROWS_WITH(plan_verify(scenario, with_claims({{"c", "always[0, t_fin] e_x <= 1", "f.ini:3"}})),
                    Catch::Contains("f.ini:3") && Catch::Contains("unknown parameter") && Catch::Contains("t_end"));
  CHECK_THROWS_WITH(plan_verify(scenario, with_claims({{"pd_settles", "e_x <= 1", "--claim"}})),
                    Catch::Contains("given twice") && Catch::Contains("controller 'pd'"));
  CHECK_THROWS_WITH(plan_verify(scenario, with_claims({{"theorem1.mine", "e_x <= 1", "--claim"}})),
                    Catch::Contains("claims of section 4"));
  CHECK_THROWS_WITH(plan_verify(scenario, with_claims({{"c", "abs(e_x) <=", "--claim"}})),
                    Catch::Contains("claim 'c'") && Catch::Contains("at character 12"));
  const Scenario ftsmc(load_scenario_values(paper51, {"controller.name=ftsmc"}));
  CHECK_THROWS_WITH(plan_verify(ftsmc, with_claims({})),
                    Catch::Contains("not built on the predefined-time manifold") && Catch::Contains("--claim NAME=FORMULA") &&
                        Catch::Contains("[claims]"));
  CHECK(plan_verify(ftsmc, with_claims({{"c", "always abs(state_integral_x) <= 1e3", "--claim"}})).formulas.size() == 1);
}

TEST_CASE("Claim parameters hold T, the run's span, the band and the controller's reported numbers") {
  const Scenario scenario(load_scenario_values(paper51, {"controller.name=pt-ntsmc"}));
  const auto p = claim_parameters(scenario);
  CHECK(p.at("T") == scenario.controller().time_events().at(0).time);
  CHECK(p.at("t_end") == scenario.span().t_final);
  CHECK(p.at("t0") == scenario.span().t0);
  CHECK(p.at("tol_psi") == scenario.loop().options().convergence_tolerance[2]);
  CHECK(p.count("boundary_layer"));
}

TEST_CASE("usvtrack verify judges a PD plugin's claims and the user's, writing them to claims.json") {
  const fs::path dir = usv::testing::scratch_path("verify-formula");
  fs::create_directories(dir);
  const fs::path config = dir / "pd.ini";
  {
    std::ofstream out(config);
    out << "[controller]\nname = pd\n[simulation]\nduration = 1\n[claims]\nnear = always abs(e_y) <= 50\n";
  }
  const fs::path file = dir / "more.claims";
  {
    std::ofstream out(file);
    out << "# a claims file\nfar = eventually[0, 0.5] abs(e_x) >= 1e6\n";
  }
  const fs::path out = dir / "out";
  const auto r = usv::testing::run_cli(std::string("verify --plugin ") + USVTRACK_TEST_PD_PLUGIN + " --config " +
                                       config.string() + " --claims " + file.string() +
                                       " --claim 'yaw=always abs(e_psi) <= 10' --confirm 0 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("not the claims of section 4"));
  const JsonValue json = read_json_file((out / "claims.json").string());
  std::vector<std::string> names, verdicts;
  for (const auto& c : json.find("claims")->items()) {
    names.push_back(c.find("name")->string());
    verdicts.push_back(c.find("verdict")->string());
  }
  CHECK(names == std::vector<std::string>{"near", "far", "yaw", "pd_actuators_withhold", "pd_settles"});
  CHECK(verdicts[0] == "holds");
  CHECK(verdicts[1] == "violated");
  CHECK(verdicts[2] == "holds");
  CHECK(fs::exists(out / "timeseries.csv"));
  // A bad claim is refused before anything is written, naming the line it came from.
  const auto bad = usv::testing::run_cli(std::string("verify --plugin ") + USVTRACK_TEST_PD_PLUGIN + " --config " +
                                         config.string() + " --claim 'c=always abs(e_q) <= 1' --out " +
                                         (dir / "bad").string());
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("unknown signal 'e_q'"));
  CHECK_FALSE(fs::exists(dir / "bad"));
}
