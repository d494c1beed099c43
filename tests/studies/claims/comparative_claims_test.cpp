// The paper's comparative claims as checks (studies/claims/comparative_claims.cpp).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "usvtrack/studies/claims/comparative_claims.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

StudyRunResult run_with_iae(double x, double y, double psi) {
  StudyRunResult r;
  r.status = RunStatus::completed;
  r.metrics.iae = Vec3(x, y, psi);
  r.metrics.itae = 2.0 * r.metrics.iae;
  return r;
}

ComparativeClaimPlan plan() {
  ComparativeClaimPlan p;
  p.proposed = "new";
  p.iae_reduction["base"] = Vec3(10.0, 50.0, 20.0);
  return p;
}

const ReductionClaim& claim_of(const std::vector<ReductionClaim>& claims, const std::string& baseline, int dof) {
  for (const auto& c : claims)
    if (c.baseline == baseline && c.dof == dof && c.metric == "iae") return c;
  FAIL("no claim for " << baseline << " DOF " << dof);
  return claims.front();
}

}  // namespace

TEST_CASE("a reduction claim holds on one sea when 100 (1 - proposed / baseline) reaches the claimed percentage") {
  // x: 1 - 0.9 / 1 = 10%: holds (the paper rounds to 0.1); y: 1 - 0.6 / 1 = 40% < 50%: violated;
  // psi: the proposed law is worse, a negative reduction.
  const ComparisonRuns sea{{"new", run_with_iae(0.9, 0.6, 1.2)}, {"base", run_with_iae(1.0, 1.0, 1.0)},
                           {"base[anti_windup=conditional]", run_with_iae(0.95, 0.6, 1.0)}, {"other", run_with_iae(1, 1, 1)}};
  const auto claims = evaluate_reduction_claims(plan(), sea, {});
  REQUIRE(claims.size() == 6);  // 3 DOFs for each variant of "base"; "other" has no claim
  CHECK(*claim_of(claims, "base", 0).on_sea == Approx(10.0));
  CHECK(claim_of(claims, "base", 0).verdict_on_sea == Verdict::holds);
  CHECK(claim_of(claims, "base", 1).verdict_on_sea == Verdict::violated);
  CHECK(*claim_of(claims, "base", 2).on_sea == Approx(-20.0));
  CHECK(claim_of(claims, "base", 2).verdict_on_sea == Verdict::violated);
  CHECK(*claim_of(claims, "base[anti_windup=conditional]", 0).on_sea == Approx(100.0 * (1.0 - 0.9 / 0.95)));
  CHECK(claim_of(claims, "base", 0).verdict_over_seas == Verdict::not_reached);  // no seas
  // A failed run of the pair leaves the claim undecided.
  ComparisonRuns broken = sea;
  broken[1].second.status = RunStatus::failed;
  CHECK(claim_of(evaluate_reduction_claims(plan(), broken, {}), "base", 0).verdict_on_sea == Verdict::not_reached);
}

TEST_CASE("over the seas a reduction claim holds, is violated or is inconclusive by the 95% interval of the paired mean") {
  std::vector<ComparisonRuns> seas;
  // x: reductions 11, 13, 12, 14 (interval above 10%); y: 45, 55, 40, 60 (straddles 50%);
  // psi: 5, 6, 5, 6 (below 20%).
  const double x[4] = {0.89, 0.87, 0.88, 0.86}, y[4] = {0.55, 0.45, 0.60, 0.40}, psi[4] = {0.95, 0.94, 0.95, 0.94};
  for (int k = 0; k < 4; ++k) seas.push_back({{"new", run_with_iae(x[k], y[k], psi[k])}, {"base", run_with_iae(1, 1, 1)}});
  const auto claims = evaluate_reduction_claims(plan(), seas.front(), seas);
  CHECK(claim_of(claims, "base", 0).seas == 4);
  CHECK(claim_of(claims, "base", 0).over_seas.mean == Approx(12.5));
  CHECK(claim_of(claims, "base", 0).verdict_over_seas == Verdict::holds);
  CHECK(claim_of(claims, "base", 1).verdict_over_seas == Verdict::inconclusive);
  CHECK(claim_of(claims, "base", 2).verdict_over_seas == Verdict::violated);
  CHECK(claim_of(claims, "base", 2).better.successes == 4);  // better in every sea, by less than claimed
  const auto records = reduction_claim_records(claims);
  REQUIRE(records.size() == 3);
  CHECK(records[1].verdict == Verdict::inconclusive);
  CHECK_THAT(records[0].name, Catch::Contains("reduction.iae_x.vs.base"));
  CHECK_THAT(reduction_claims_markdown(claims, 4), Catch::Contains("claimed 10.0%") && Catch::Contains("1 of 3"));
}

TEST_CASE("reproduce judges a plan's comparative claims for every variant on its sea and over a Monte Carlo of seas") {
  const auto work = scratch_path("reproduce-claims");
  fs::create_directories(work);
  fs::copy_file(fs::path(USVTRACK_SOURCE_DIR) / "configs/paper-5.2.ini", work / "paper-5.2.ini");
  std::ofstream(work / "plan.ini")
      << "[reproduce]\nstudies = waves\n\n[waves]\nkind = compare\nconfig = paper-5.2.ini\n"
         "controllers = adaptive-pt-ntsmc, ftsmc, ftsmc[anti_windup=back_calculation]\n"
         "set.simulation.duration = 4\nset.waves.frequency_bands = 10\nset.waves.directions = 10\n"
         "paper.iae.ftsmc = 2.5965, 4.5991, 1.3729\n"
         "claims.proposed = adaptive-pt-ntsmc\nclaims.iae.ftsmc = 29.2, 52.6, 49.8\nclaims.seeds = 2\n";
  const auto r = run_cli("reproduce --plan " + (work / "plan.ini").string() + " --no-figures --quiet --out " +
                         (work / "out").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string report = read_text(work / "out" / "REPORT.md");
  CHECK_THAT(report, Catch::Contains("| against FTSMC | IAE_x, claimed 29.2%") &&
                         Catch::Contains("| FTSMC (as written) |") &&
                         Catch::Contains("| FTSMC [anti_windup=back_calculation] |"));
  // The variant's row sits beside the paper's FTSMC row.
  CHECK_THAT(report, Catch::Contains("| FTSMC [anti_windup=back_calculation] | 2.5965 |"));
  CHECK(fs::exists(work / "out" / "waves" / "reduction_claims.json"));
  CHECK(fs::exists(work / "out" / "waves" / "seas" / "2" / "ftsmc_anti_windup-back_calculation" / "summary.json"));
  // The claims read the seas runs' metrics only: those runs write no time series, the comparison's do.
  CHECK_FALSE(fs::exists(work / "out" / "waves" / "seas" / "2" / "ftsmc_anti_windup-back_calculation" / "timeseries.csv"));
  CHECK(fs::exists(work / "out" / "waves" / "ftsmc" / "timeseries.csv"));
  const CsvTable seas_runs = read_csv_table(work / "out" / "waves" / "seas" / "runs.csv");
  REQUIRE(seas_runs.rows.size() == 6);  // 3 controllers on 2 seas
  CHECK(seas_runs.cell(5, "seed") == "2");
  CHECK(seas_runs.cell(5, "run") == "ftsmc[anti_windup=back_calculation]");
  CHECK(seas_runs.cell(5, "status") == "completed");
}
