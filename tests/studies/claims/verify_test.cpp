#include <catch2/catch.hpp>

#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/claims/cross_run.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "usvtrack/studies/claims/verify.hpp"
#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
namespace fs = std::filesystem;

namespace {

const std::string paper51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

Scenario scenario_51(std::vector<std::string> overrides) {
  overrides.push_back("controller.name=pt-ntsmc");
  return Scenario(load_scenario_values(paper51, overrides));
}

const ClaimResult& find_claim(const std::vector<ClaimResult>& claims, const std::string& name) {
  for (const auto& c : claims)
    if (c.name == name) return c;
  FAIL("no claim named " << name);
  return claims.front();
}

VerifyOptions quiet() {
  VerifyOptions o;
  o.figures = false;
  return o;
}

}  // namespace

TEST_CASE("the lumped disturbance of eq. (7) closes eq. (8): PT-NTSMC's switching acceleration is -(D1 + rho) sat(s)") {
  // X_ddot - X_ddot_eq - Mbar_n^{-1} dbar_l must be exactly the law's switching term of eq. (32),
  // which holds only if dbar_l (with the S(r) terms cancelled) is right.
  const Scenario scenario = scenario_51({"simulation.duration=3"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  const auto& names = r.trace.controller_signal_names;
  const auto d1_at = std::find(names.begin(), names.end(), "D1") - names.begin();
  REQUIRE(d1_at < long(names.size()));
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < r.trace.samples.size(); ++k) {
    const auto& s = r.trace.samples[k];
    const double D1 = r.trace.controller_signals[k][d1_at];
    const Vec3 expected = -(D1 + r.context.rho) * sat(s.s, r.context.boundary_layer);
    worst = std::max(worst, (s.switching_accel - expected).cwiseAbs().maxCoeff());
    scale = std::max(scale, expected.cwiseAbs().maxCoeff());
  }
  REQUIRE(scale > 1e-3);
  CHECK(worst <= 1e-7 * std::max(1.0, scale));
}

TEST_CASE("dV1/dt from eq. (29) at the plant's acceleration matches the finite differences of V1") {
  // Tight tolerances: the test is of eq. (29), so the sampled V1 must be accurate far beyond the
  // finite differences' own error (at rtol 1e-7 the interpolated samples' error shows).
  const Scenario scenario = scenario_51({"simulation.duration=2", "simulation.output_interval=0.0005",
                                         "solver.rtol=1e-10", "solver.atol=1e-12"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  const auto& s = r.trace.samples;
  REQUIRE(s.size() > 100);
  double worst = 0.0, scale = 0.0;
  // The first 5 ms (the law's fast initial transient) are not resolved by the 0.5 ms samples.
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    if (s[k].t < 0.005) continue;
    const double fd = (s[k + 1].V1 - s[k - 1].V1) / (s[k + 1].t - s[k - 1].t);
    worst = std::max(worst, std::abs(fd - s[k].dV1));
    scale = std::max(scale, std::abs(s[k].dV1));
  }
  REQUIRE(scale > 0.0);
  CHECK(worst <= 0.02 * scale);
}

TEST_CASE("under the paper's section 5.1 settings s stays inside the boundary layer and eta_e settles by T_c") {
  const Scenario scenario = scenario_51({"simulation.duration=3"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  const auto& t1 = find_claim(r.claims, "theorem1.sliding_mode");
  CHECK(t1.verdict == Verdict::holds_within_tolerance);
  CHECK(t1.margin > 0.0);
  for (const char* dof : {"x", "y", "psi"}) {
    const auto& c = find_claim(r.claims, std::string("theorem2.eta_e_settling.") + dof);
    CHECK(c.verdict == Verdict::holds_within_tolerance);
    REQUIRE(c.time);
    CHECK(*c.time <= 1.0);
  }
  // with sat in place of sign, V1 does rise inside the layer: the literal claim fails
  CHECK(find_claim(r.claims, "lyapunov.V1_nonincreasing").verdict == Verdict::violated);
  CHECK(find_claim(r.claims, "theorem3").verdict == Verdict::not_applicable);
}

TEST_CASE("a controller with a deliberately wrong switching gain makes Theorem 1 report violated") {
  // l = 0 and a tiny rho: the switching term of eq. (32) cannot dominate dbar_l, so s leaves the layer.
  const Scenario scenario =
      scenario_51({"simulation.duration=3", "pt-ntsmc.disturbance_bound_l=0", "pt-ntsmc.rho=1e-6"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  const auto& t1 = find_claim(r.claims, "theorem1.sliding_mode");
  CHECK(t1.verdict == Verdict::violated);
  CHECK(t1.margin < 0.0);
  REQUIRE(t1.time);
  CHECK(find_claim(r.claims, "eq35.switching_dominates").verdict == Verdict::violated);
  CHECK(find_claim(r.claims, "lyapunov.V1_outside_layer").verdict == Verdict::violated);
}

TEST_CASE("a run cut short before T_c makes the convergence claims report not reached") {
  const Scenario scenario = scenario_51({"simulation.duration=0.5"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  for (const char* dof : {"x", "y", "psi"}) {
    CHECK(find_claim(r.claims, std::string("theorem2.eta_e_settling.") + dof).verdict == Verdict::not_reached);
    CHECK(find_claim(r.claims, std::string("theorem2.X_settling.") + dof).verdict == Verdict::not_reached);
    CHECK(find_claim(r.claims, std::string("lemma2.V2.") + dof).verdict == Verdict::not_reached);
  }
}

TEST_CASE("verify refuses a controller without the predefined-time manifold, naming what is allowed") {
  const Scenario scenario = Scenario(load_scenario_values(paper51, {"controller.name=ftsmc"}));
  CHECK_THROWS_WITH(verify_run(scenario, "", quiet()), Catch::Contains("ftsmc") && Catch::Contains("pt-ntsmc"));
}

TEST_CASE("the adaptive law's claims of Theorem 3 are evaluated on its l_hat state") {
  const Scenario scenario = Scenario(load_scenario_values(
      paper51, {"controller.name=adaptive-pt-ntsmc", "simulation.duration=4"}));
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  REQUIRE(r.trace.adaptive());
  const auto& premise = find_claim(r.claims, "theorem3.premise");
  const double l = estimated_disturbance_bound(r.trace);
  REQUIRE(premise.measured.size() >= 1);
  CHECK(premise.measured[0].second == Approx(r.context.varsigma * l));
  CHECK(premise.verdict == (r.context.varsigma * l < 1.0 ? Verdict::holds : Verdict::violated));
  // l_hat never decreases under eq. (43)
  for (std::size_t k = 1; k < r.trace.samples.size(); ++k)
    CHECK(r.trace.samples[k].l_hat >= r.trace.samples[k - 1].l_hat);
}

TEST_CASE("usvtrack verify writes claims.json, claims.md and the Lyapunov time series of the run") {
  const fs::path out = usv::testing::scratch_path("verify-cli");
  const auto r = usv::testing::run_cli("verify --config " + paper51 +
                                       " --controller pt-ntsmc --set simulation.duration=1.5 --no-figures --out " +
                                       out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const JsonValue doc = read_json_file((out / "claims.json").string());
  const auto& claims = doc.find("claims")->items();
  REQUIRE(claims.size() > 10);
  for (const auto& c : claims) {
    CHECK(c.find("name"));
    CHECK(c.find("equations"));
    CHECK(c.find("measured"));
    CHECK(c.find("bound"));
    CHECK(c.find("verdict"));
    CHECK(c.find("margin"));
  }
  const std::string md = usv::testing::read_text(out / "claims.md");
  CHECK(md.find("theorem1.sliding_mode") != std::string::npos);
  CHECK(md.find("disabled (--no-figures)") != std::string::npos);
  const std::string csv = usv::testing::read_text(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"V1", "dV1_dt", "s_norm", "d_l_norm", ",H,", "layer_h"})
    CHECK(header.find(col) != std::string::npos);
}

TEST_CASE("usvtrack verify exits with status 2 for a controller the claims do not apply to, writing nothing") {
  const fs::path out = usv::testing::scratch_path("verify-bad");
  const auto r = usv::testing::run_cli("verify --config " + paper51 + " --controller ftsmc --no-figures --out " +
                                       out.string());
  CHECK(r.status == 2);
  CHECK(r.output.find("manifold") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("over the paper's five initial positions the errors settle before T = 1 s (cross-run claim)") {
  const fs::path dir = usv::testing::scratch_path("verify-sweep");
  const std::vector<std::string> cases = {"-1,-2,-pi/6", "-0.5,-6,pi/6", "1,-2.5,-2*pi/3", "-1.5,-5,pi/3",
                                          "1.5,-5.5,pi/4"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path run_dir = dir / ("case" + std::to_string(i + 1));
    fs::create_directories(run_dir);
    const Scenario s = scenario_51({"initial.eta=" + cases[i], "simulation.duration=2", "output.timeseries=false"});
    execute_run(s, run_dir.string());
  }
  const auto runs = read_run_summaries(dir.string());
  REQUIRE(runs.size() == 5);
  const ClaimResult c = evaluate_predefined_time_property(runs);
  CHECK(c.verdict == Verdict::holds_within_tolerance);
  CHECK(c.margin > 0.0);

  const auto r = usv::testing::run_cli("verify --sweep " + dir.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(fs::exists(dir / "claims.json"));
  CHECK(usv::testing::read_text(dir / "claims.md").find("case5") != std::string::npos);
}

TEST_CASE("on a run the solver did not finish no claim holds: they are not reached or violated") {
  // sign switching (eq. 32 as printed) chatters; one step allowed per output interval stops the solver early
  const Scenario scenario = scenario_51({"simulation.duration=2", "pt-ntsmc.switching=sign", "solver.max_steps=1"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  REQUIRE_FALSE(r.run.simulation.completed);
  for (const auto& c : r.claims) {
    INFO(c.name);
    CHECK(c.verdict != Verdict::holds);
    CHECK(c.verdict != Verdict::holds_within_tolerance);
  }
}

TEST_CASE("a run that fails where it starts is verified as the run reports it: failed, its reason in the claims") {
  // The test-only disturbance throws from its first evaluation, the first output sample, outside
  // the solver's callbacks: the run's failure handling makes that a failed run, not an error.
  const Scenario scenario =
      scenario_51({"disturbance.type=fault-injection", "fault-injection.kind=throw", "fault-injection.onset=0",
                   "simulation.duration=1"});
  const auto out = usv::testing::scratch_path("verify-failed-at-start");
  fs::create_directories(out);
  const VerifyRunResult r = verify_run(scenario, out.string(), quiet());
  CHECK(r.run.status == RunStatus::failed);
  CHECK_THAT(r.run.failure_reason, Catch::Contains("injected fault"));
  CHECK(r.trace.samples.empty());
  REQUIRE_FALSE(r.claims.empty());
  for (const auto& c : r.claims) {
    INFO(c.name);
    CHECK(c.verdict != Verdict::holds);
    CHECK(c.verdict != Verdict::holds_within_tolerance);
  }
  const JsonValue claims = read_json_file((out / "claims.json").string());
  CHECK(claims.find("status")->string() == "failed");
  CHECK_THAT(claims.find("failure")->string(), Catch::Contains("injected fault"));
}

TEST_CASE("verify takes its settling times from the run it checks: the same as the run's summary") {
  const Scenario scenario = scenario_51({"simulation.duration=3"});
  const VerifyRunResult r = verify_run(scenario, "", quiet());
  const RunRecord alone = execute_run(scenario);
  REQUIRE(r.run.status == RunStatus::completed);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(alone.metrics.convergence_time[i].has_value());
    CHECK(r.trace.eta_e_convergence[i] == alone.metrics.convergence_time[i]);
  }
  CHECK(r.trace.eta_e_convergence_overall == alone.metrics.convergence_time_overall);
  CHECK(r.run.metrics.iae == alone.metrics.iae);
  CHECK(r.run.simulation.stats.steps == alone.simulation.stats.steps);
}

TEST_CASE("verify draws the figures of V1, dV1/dt and |s| against h, and says so in claims.md when matplotlib is missing") {
  const Scenario scenario = scenario_51({"simulation.duration=1.2"});
  {
    const fs::path out = usv::testing::scratch_path("verify-figures");
    fs::create_directories(out);
    VerifyOptions o;
    const VerifyRunResult r = verify_run(scenario, out.string(), o);
    INFO(r.figures_status);
    CHECK(fs::exists(out / "claims_V1.png"));
    CHECK(fs::exists(out / "claims_dV1.png"));
    CHECK(fs::exists(out / "claims_s.png"));
  }
  {
    // an interpreter without site-packages cannot import matplotlib
    const fs::path out = usv::testing::scratch_path("verify-no-matplotlib");
    fs::create_directories(out);
    const fs::path python = out.parent_path() / "python-without-site";
    {
      std::ofstream w(python);
      w << "#!/bin/sh\nexec /usr/bin/python3 -S -I \"$@\"\n";
    }
    fs::permissions(python, fs::perms::owner_all);
    VerifyOptions o;
    o.python = python.string();
    const VerifyRunResult r = verify_run(scenario, out.string(), o);
    CHECK(r.figures_status.find("matplotlib is not available") != std::string::npos);
    CHECK(usv::testing::read_text(out / "claims.md").find("matplotlib is not available") != std::string::npos);
    CHECK_FALSE(fs::exists(out / "claims_V1.png"));
  }
}

namespace {
std::size_t violated_in(const fs::path& claims_json) {
  const JsonValue doc = read_json_file(claims_json.string());
  std::size_t n = 0;
  for (const auto& c : doc.find("claims")->items()) n += c.find("verdict")->string() == "violated";
  return n;
}
}  // namespace

TEST_CASE("verify --strict exits with status 3 exactly when claims.json holds a violated verdict") {
  const fs::path clean = usv::testing::scratch_path("verify-strict-clean"), faulty = usv::testing::scratch_path("verify-strict-faulty");
  // The nominal plant without disturbance: nothing for a claim to fail on.
  const auto ok = usv::testing::run_cli("verify --config " + paper51 +
                                        " --controller pt-ntsmc --set disturbance.type=none --set vessel.uncertainty=none"
                                        " --set simulation.duration=3 --no-figures --strict --out " + clean.string());
  INFO(ok.output);
  CHECK(ok.status == 0);
  CHECK(violated_in(clean / "claims.json") == 0);
  // Section 5.1 as published: V1 rises inside the boundary layer (docs/REPRODUCTION.md).
  const auto strict = usv::testing::run_cli("verify --config " + paper51 +
                                            " --controller pt-ntsmc --set simulation.duration=1.5 --no-figures --strict --out " +
                                            faulty.string());
  INFO(strict.output);
  CHECK(strict.status == 3);
  CHECK(violated_in(faulty / "claims.json") > 0);
  CHECK_THAT(strict.output, Catch::Contains("--strict") && Catch::Contains("violated"));
  // Without --strict the same run exits 0, as before.
  const auto lenient = usv::testing::run_cli("verify --config " + paper51 +
                                             " --controller pt-ntsmc --set simulation.duration=1.5 --no-figures --force --out " +
                                             faulty.string());
  CHECK(lenient.status == 0);
}

TEST_CASE("a claim whose condition never arose is not exercised, and claims.md states each claim and its inequality") {
  const fs::path out = usv::testing::scratch_path("verify-not-exercised");
  const auto r = usv::testing::run_cli("verify --config " + paper51 +
                                       " --controller pt-ntsmc --set disturbance.type=none --set vessel.uncertainty=none"
                                       " --set simulation.duration=2 --no-figures --out " + out.string());
  REQUIRE(r.status == 0);
  const JsonValue doc = read_json_file((out / "claims.json").string());
  bool found = false;
  for (const auto& c : doc.find("claims")->items()) {
    if (c.find("verdict")->string() != "not applicable") CHECK_FALSE(c.find("inequality")->string().empty());
    if (c.find("name")->string() != "lyapunov.V1_outside_layer") continue;
    found = true;
    CHECK(c.find("verdict")->string() == "not exercised");  // s stayed inside the layer all along
    CHECK_THAT(c.find("note")->string(), Catch::Contains("never left the layer"));
  }
  CHECK(found);
  const std::string md = usv::testing::read_text(out / "claims.md");
  CHECK_THAT(md, Catch::Contains("- Claim: s(t) = 0 for all t") && Catch::Contains("- Checked: max over t and i of |s_i(t)| <= h") &&
                     Catch::Contains("bound minus what was measured"));
  // Numbers are rounded for reading: no 16-digit mantissas on the page (claims.json keeps them).
  for (std::size_t i = 0, run = 0; i < md.size(); ++i) {
    run = std::isdigit(static_cast<unsigned char>(md[i])) ? run + 1 : 0;
    if (run > 8) FAIL("an unrounded number in claims.md near: " << md.substr(i > 30 ? i - 30 : 0, 60));
  }
}

TEST_CASE("verify --sweep of a sweep still running is refused naming its pid and writes nothing there, and once "
          "stopped it is refused as unfinished") {
  using namespace usv::testing;
  const fs::path sweep = scratch_path("verify-running-sweep"), log = scratch_path("verify-running-sweep.log");
  const fs::path claims = scratch_path("verify-running-claims"), verify_log = scratch_path("verify-running.log");
  // Six slow runs, one at a time: the first takes far longer than the checks below.
  const pid_t writer = spawn_cli({"sweep", "--config", paper51, "--controller", "pt-ntsmc", "--grid",
                                  "pt-ntsmc.predefined_time=1,2,3,4,5,6", "--set", "simulation.duration=100000",
                                  "--set", "output.timeseries=false", "--no-figures", "--quiet", "--jobs", "1", "--out",
                                  sweep.string()},
                                 log);
  REQUIRE(writer > 0);
  REQUIRE(wait_for_path(writer, sweep / "journal"));
  const std::string pid = "(pid " + std::to_string(writer) + ")";
  for (const Args& args : {Args{"verify", "--sweep", sweep.string()},
                           Args{"verify", "--sweep", sweep.string(), "--out", claims.string()},
                           Args{"verify", "--sweep", sweep.string(), "--out", sweep.string(), "--force"}}) {
    const Ended e = run_to_end(args, verify_log);
    INFO(e.output);
    CHECK(e.status == 2);
    CHECK(e.output.find("--sweep '" + sweep.string() + "' is being written by another usvtrack " + pid) !=
          std::string::npos);
  }
  CHECK_FALSE(fs::exists(sweep / "claims.json"));
  CHECK_FALSE(fs::exists(sweep / "claims.md"));
  CHECK_FALSE(fs::exists(claims));
  CHECK(fs::exists(sweep / "runs.csv.tmp"));  // the writer's files untouched
  ::kill(writer, SIGKILL);
  wait_for(writer, log);
  const Ended stopped = run_to_end({"verify", "--sweep", sweep.string()}, verify_log);
  INFO(stopped.output);
  CHECK(stopped.status == 2);
  CHECK(stopped.output.find("holds a sweep that did not finish: its journal records 0 of 6 runs") != std::string::npos);
  CHECK(stopped.output.find("--resume") != std::string::npos);
  CHECK_FALSE(fs::exists(sweep / "claims.json"));
}

TEST_CASE("a claim violated by the integration error alone is reported numerical, with its excess at each tolerance tried") {
  // At rtol 1e-3 the loop leaves the boundary layer and X_x settles late; at 1e-4 and 1e-5 (and
  // half, then a quarter, of the output interval) both claims hold.
  VerifyOptions options = quiet();
  const Scenario loose = scenario_51({"solver.rtol=1e-3", "solver.atol=1e-6", "pt-ntsmc.disturbance_bound_l=40"});
  const VerifyRunResult r = verify_run(loose, "", options);
  for (const char* name : {"theorem1.sliding_mode", "theorem2.X_settling.x"}) {
    INFO(name);
    const ClaimResult& c = find_claim(r.claims, name);
    CHECK(c.verdict == Verdict::numerical);
    REQUIRE(c.confirmation);
    const Confirmation& conf = *c.confirmation;
    CHECK(conf.conclusion == "numerical");
    REQUIRE(conf.runs.size() == 3);
    CHECK(conf.runs[0].rtol == Approx(1e-3));
    CHECK(conf.runs[1].rtol == Approx(1e-4));
    CHECK(conf.runs[2].rtol == Approx(1e-5));
    CHECK(conf.runs[1].atol == Approx(1e-7));
    CHECK(conf.runs[2].output_interval == Approx(conf.runs[0].output_interval / 4));
    CHECK(conf.runs[0].excess == Approx(-c.margin));
    CHECK(conf.runs[0].excess > 0.0);
    CHECK(conf.runs[2].excess == 0.0);
    CHECK(verdict_holds(*conf.runs[2].verdict));
    CHECK_THAT(c.note, Catch::Contains("numerical: the claim"));
  }
  // The controller's l below the disturbance it meets is the setting's, not the numerics': the
  // excess stays, and the violation is confirmed.
  const ClaimResult& bound = find_claim(r.claims, "assumption2.disturbance_bound");
  CHECK(bound.verdict == Verdict::violated);
  REQUIRE(bound.confirmation);
  CHECK(bound.confirmation->conclusion == "confirmed");
  const auto& runs = bound.confirmation->runs;
  CHECK(runs[2].excess > 1.0);
  CHECK(runs[2].excess * options.confirmation_shrink > runs[1].excess);
  // Lemma 2 for psi: the large excess of the loose run goes, but at the finest sampling a small
  // one just after t = 0 comes back; that is not an excess that vanishes with the numerics.
  const ClaimResult& lemma = find_claim(r.claims, "lemma2.V2.psi");
  REQUIRE(lemma.confirmation);
  CHECK(lemma.confirmation->runs[0].excess > 0.1);
  CHECK(lemma.confirmation->runs[2].excess > 0.0);
  CHECK(lemma.verdict == Verdict::violated);
  CHECK(lemma.confirmation->conclusion == "confirmed");
  // Claims that held are not repeated.
  CHECK_FALSE(find_claim(r.claims, "theorem1.initial_sliding").confirmation);
  // Without confirmation the same excesses are reported as found.
  options.confirmation_levels = 0;
  const VerifyRunResult unconfirmed = verify_run(loose, "", options);
  CHECK(find_claim(unconfirmed.claims, "theorem1.sliding_mode").verdict == Verdict::violated);
  CHECK_FALSE(find_claim(unconfirmed.claims, "theorem1.sliding_mode").confirmation);
}

TEST_CASE("verify --strict counts confirmed violations only, and claims.json holds each confirmation's runs and rule") {
  const fs::path out = usv::testing::scratch_path("verify-confirm");
  const auto ran = usv::testing::run_cli("verify --config " + paper51 +
                                         " --controller pt-ntsmc --set solver.rtol=1e-3 --set solver.atol=1e-6"
                                         " --set pt-ntsmc.disturbance_bound_l=40 --no-figures --strict --out " + out.string());
  INFO(ran.output);
  CHECK(ran.status == 3);
  const JsonValue claims = read_json_file((out / "claims.json").string());
  int violated = 0, numerical = 0;
  for (const auto& c : claims.find("claims")->items()) {
    const std::string verdict = c.find("verdict")->string();
    violated += verdict == "violated";
    numerical += verdict == "numerical";
    if (verdict == "violated" || verdict == "numerical") {
      const JsonValue& conf = *c.find("confirmation");
      CHECK(conf.find("conclusion")->string() == (verdict == "numerical" ? "numerical" : "confirmed"));
      CHECK_THAT(conf.find("rule")->string(), Catch::Contains("divided by 10"));
      CHECK(conf.find("runs")->items()[0].find("rtol")->number() == Approx(1e-3));
      CHECK(conf.find("runs")->items().size() == 3);
    }
  }
  CHECK(numerical >= 1);
  CHECK(claims.find("verdict_counts")->find("numerical")->number() == numerical);
  CHECK_THAT(ran.output, Catch::Contains("--strict: " + std::to_string(violated) + " of"));
  CHECK_THAT(ran.output, Catch::Contains("; numerical: the claim"));
  CHECK_THAT(ran.output, Catch::Contains("violated, confirmed at rtol"));
  const auto refused = usv::testing::run_cli("verify --config " + paper51 + " --confirm 9 --no-figures --out " +
                                             usv::testing::scratch_path("verify-confirm-bad").string());
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, Catch::Contains("--confirm = 9; allowed: 0"));
}
