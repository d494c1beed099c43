#pragma once
// ensemble: members that draw any config keys from distributions by a design (random, Latin
// hypercube, Sobol), for one controller or, as a paired comparison, for each of several on every
// member's same draws and sea (its plan: plan_ensemble, studies/drivers/study_plans.hpp). Writes
//   runs.csv        one row per run: index, member, controller (paired), the drawn values by name,
//                   then the result columns; the same byte for byte for any --jobs or MPI ranks;
//   timings.csv, study.json, runs/NNN/ (runs/NNN/<controller>/ when paired);
//   statistics.csv  the Monte Carlo statistics of every metric (studies/drivers/montecarlo.hpp) per
//                   controller, and statistics.md;
//   comparison.csv  paired: every metric of each controller against the first
//                   (studies/drivers/paired_comparison.hpp); comparison.md; claims.csv with the
//                   verdict of each --claim;
//   sensitivity.csv a Saltelli design (--design saltelli): the first-order and total Sobol indices of
//                   every metric for every drawn key, per controller (ensemble_sensitivity.hpp);
//                   sensitivity.md.
// A Monte Carlo study is the ensemble of one draw, `SEED_KEY ~ sequence(FIRST)`; the montecarlo
// command stays as it is, with its envelope.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/ensemble_sensitivity.hpp"
#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/drivers/paired_comparison.hpp"
#include "usvtrack/studies/drivers/study_tables.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/manifest.hpp"

namespace usv {

class EnsembleTables : public StudyTables {
 public:
  explicit EnsembleTables(const StudyPlan& plan);
  void add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) override;
  void finish() override;
  void report(std::ostream& out, const StudyTally& tally) const override;
  std::string listing() const override { return "runs.csv"; }

  std::pair<std::size_t, std::size_t> violated_claims() const override;
  // The claims' verdicts, once finished (empty without claims).
  const std::vector<ClaimJudgement>& judgements() const { return judgements_; }

 private:
  const StudyPlan& plan_;
  const EnsembleLayout& layout_;
  AtomicFile runs_csv_, timings_csv_;
  StudyManifestWriter manifest_;
  std::vector<MetricSamples> samples_;  // per controller
  std::optional<PairedSamples> paired_;
  std::optional<SensitivitySamples> sensitivity_;  // a Saltelli design
  std::vector<ClaimJudgement> judgements_;
};

}  // namespace usv
