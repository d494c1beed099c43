#pragma once
// montecarlo: N realizations of the disturbance (seeds first .. first + N - 1 of a seed key)
// for one controller. Writes what a sweep over the seed writes, plus statistics.csv and
// statistics.md: count, mean, standard deviation, min, quantiles and max of every metric
// over the completed runs (a DOF that did not converge adds no convergence time; count says
// how many did).
#include <string>
#include <utility>
#include <vector>

#include "studies/study/statistics.hpp"
#include "studies/study/sweep.hpp"

namespace usv {

struct MonteCarloRequest {
  std::string config;
  std::vector<std::string> overrides;
  std::string controller;
  std::string seed_key;  // empty: "<disturbance.type>.seed"
  long seeds = 0;
  long first_seed = 1;
  std::string out_dir;
  StudyOptions options;
};

// The seed key of the request (its own, or "<disturbance.type>.seed"); throws ConfigError
// when the key does not exist.
std::string resolve_seed_key(const MonteCarloRequest& request);

StudyTally run_montecarlo(const MonteCarloRequest& request);

// The numeric metrics (numeric_metrics) of a study's runs, one sample each: exact quantiles
// need the whole sample, 8 bytes per metric and realization (26 metrics: 208 bytes), which
// is all a Monte Carlo study keeps of its runs.
class MetricSamples {
 public:
  MetricSamples();
  void add(const StudyRunResult& result);  // an undefined value adds nothing to its metric
  std::vector<std::pair<std::string, SampleStatistics>> statistics() const;  // in column order

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> samples_;
};

std::string statistics_csv(const MetricSamples& samples);
std::string statistics_markdown(const MetricSamples& samples);

}  // namespace usv
