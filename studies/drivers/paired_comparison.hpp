#pragma once
// Paired comparisons of controllers over the members of an ensemble: every controller ran on each
// member's same conditions (the same draws, the same sea: common random numbers), so a metric's
// values pair by member and the differences between controllers carry none of the members'
// spread. For A against B, per metric (each DOF its own column: iae_x, iae_y, iae_psi, ...), over
// the members where both runs completed and both values are defined:
//   difference d = A - B          its mean with the 95% Student-t interval;
//   ratio      q = A / B          (B > 0) its mean with the 95% Student-t interval;
//   reduction  r = 100 (1 - q)    percent, as the comparative claims of section 5.2 state them;
//   wins       A < B              the fraction of members with its 95% Wilson interval (lower is better).
// A claim "A reduces METRIC by at least P% against B" is judged as section 5.2's claims are
// (studies/claims/comparative_claims.hpp): it holds when the interval of the mean reduction lies at
// or above P, is violated when it lies below, and is inconclusive otherwise.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/claims/claims.hpp"
#include "usvtrack/studies/records/study_run.hpp"
#include "usvtrack/studies/reports/statistics.hpp"

namespace usv {

// What the comparison keeps of each run: the numeric metric columns (flags excluded), nullopt
// where undefined or where the run did not complete.
using MetricRow = std::vector<std::optional<double>>;

class PairedSamples {
 public:
  explicit PairedSamples(std::vector<std::string> labels);  // the controllers (variant labels), in order
  void add(std::size_t member, std::size_t controller, const StudyRunResult& result);

  const std::vector<std::string>& labels() const { return labels_; }
  const std::vector<std::string>& metrics() const { return metrics_; }
  // The paired values of metric m for controllers a and b, over the members where both are defined.
  std::vector<std::pair<double, double>> pairs(std::size_t a, std::size_t b, std::size_t metric) const;
  std::optional<std::size_t> metric_index(const std::string& name) const;
  std::optional<std::size_t> label_index(const std::string& label) const;

 private:
  std::vector<std::string> labels_;
  std::vector<std::string> metrics_;
  std::vector<bool> flags_;                   // by column of numeric_metrics
  std::vector<std::vector<MetricRow>> rows_;  // [member][controller]
};

struct PairedMetric {
  std::string a, b, metric;
  std::size_t pairs = 0;
  double mean_a = 0.0, mean_b = 0.0;
  SampleStatistics difference, ratio, reduction;  // ratio and reduction over the pairs with B > 0
  Proportion wins;                                // members with A < B among the pairs
};

PairedMetric compare_paired(const PairedSamples& samples, std::size_t a, std::size_t b, std::size_t metric);

// Every metric of every controller against the first (the reference of --controllers), skipping a
// metric with one value over every pair (a constant such as the band or the duration).
std::vector<PairedMetric> paired_comparisons(const PairedSamples& samples);

struct PairedClaim {
  std::string text;  // as given
  std::string a, b, metric;
  double at_least = 0.0;  // percent
};

// Parses "A reduces METRIC by at least P% against B" (A, B among labels, METRIC a metric column);
// "against B" may be left out when there are two controllers. Throws ConfigError naming `origin`,
// what is wrong and the allowed form.
PairedClaim parse_paired_claim(const std::string& text, const std::vector<std::string>& labels,
                               const std::vector<std::string>& metrics, const std::string& origin);

struct ClaimJudgement {
  PairedClaim claim;
  PairedMetric comparison;
  Verdict verdict = Verdict::not_reached;  // not_reached: fewer than two pairs
};

ClaimJudgement judge_paired_claim(const PairedSamples& samples, const PairedClaim& claim);

std::string comparison_csv(const std::vector<PairedMetric>& comparisons);
std::string claims_csv(const std::vector<ClaimJudgement>& judgements);
std::string comparison_markdown(const std::vector<PairedMetric>& comparisons,
                                const std::vector<ClaimJudgement>& judgements);

// The metric columns a comparison pairs (every numeric column but the flags), for the messages.
std::vector<std::string> paired_metric_names();

}  // namespace usv
