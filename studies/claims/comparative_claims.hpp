#pragma once
// The paper's comparative claims as checks: "the proposed law reduces IAE_x, IAE_y, IAE_psi by
// 10.7%, 38.6%, 38.3% against AI-FTSMC" (Table 4's text) and the like, judged for every baseline
// variant of a comparison (the law as written, and with each anti-windup scheme) on the
// comparison's own sea and over a Monte Carlo of seas.
//
// The reduction against a baseline is r = 100 (1 - M_proposed / M_baseline) percent, per DOF and
// metric (IAE or ITAE). On one sea the claim holds when r >= the claimed reduction (to the 0.05
// points the paper rounds to). Over N seas the reductions are paired by sea; the claim holds when
// the 95% Student-t interval of their mean lies at or above the claimed value, is violated when it
// lies below, and is inconclusive otherwise. The fraction of seas in which the proposed law is
// better at all (r > 0) is given with its 95% Wilson interval.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/core/types.hpp"
#include "usvtrack/studies/reports/statistics.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "usvtrack/studies/claims/claims.hpp"

namespace usv {

struct ComparativeClaimPlan {
  std::string proposed;                        // the label of the proposed law's run
  std::map<std::string, Vec3> iae_reduction;   // baseline controller -> claimed reduction (%) per DOF
  std::map<std::string, Vec3> itae_reduction;
  long seeds = 0;                              // realizations of the Monte Carlo (0: none)
  std::string seed_key;                        // empty: "<disturbance.type>.seed"
  bool empty() const { return proposed.empty() || (iae_reduction.empty() && itae_reduction.empty()); }
};

struct ReductionClaim {
  std::string baseline;  // the baseline variant's label ("ai-ftsmc[anti_windup=conditional]")
  std::string metric;    // "iae" or "itae"
  int dof = 0;
  double claimed = 0.0;  // percent
  std::optional<double> on_sea;  // the reduction on the comparison's own sea (percent)
  Verdict verdict_on_sea = Verdict::not_reached;
  std::size_t seas = 0;          // paired realizations where both runs completed
  SampleStatistics over_seas;    // of the reductions (percent)
  Proportion better;             // seas with r > 0
  Verdict verdict_over_seas = Verdict::not_reached;
};

// The verdict of "the mean is at least `threshold`" from the 95% Student-t interval of the mean, the
// rule every comparative claim over many seas or members is judged by: holds when the interval lies
// at or above the threshold, violated when it lies below, inconclusive when it straddles it;
// not_reached without an interval (fewer than two values).
Verdict mean_at_least(const SampleStatistics& values, double threshold);

// One realization of the comparison: the label of each run and its result.
using ComparisonRuns = std::vector<std::pair<std::string, StudyRunResult>>;

// The claims for every baseline variant in `sea` whose controller the plan names; `seas` holds
// the Monte Carlo's comparisons (one per realization; empty without one).
std::vector<ReductionClaim> evaluate_reduction_claims(const ComparativeClaimPlan& plan, const ComparisonRuns& sea,
                                                      const std::vector<ComparisonRuns>& seas);

// The same as claim records (claims.json, claims.md): one per claim and variant, the verdict over
// the seas when there are any, else on the comparison's sea.
std::vector<ClaimResult> reduction_claim_records(const std::vector<ReductionClaim>& claims);

// REPORT.md's table of the claims, and a line per baseline variant saying how many hold.
std::string reduction_claims_markdown(const std::vector<ReductionClaim>& claims, long seeds);

}  // namespace usv
