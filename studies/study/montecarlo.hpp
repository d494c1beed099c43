#pragma once
// montecarlo: N realizations of the disturbance (seeds first .. first + N - 1 of a seed key)
// for one controller. Writes what a sweep over the seed writes, plus statistics.csv and
// statistics.md: count, mean, standard deviation, min, quantiles and max of every metric
// over the completed runs (a DOF that did not converge adds no convergence time; count says
// how many did).
#include <string>
#include <vector>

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

StudyOutcome run_montecarlo(const MonteCarloRequest& request);

std::string statistics_csv(const std::vector<StudyRunResult>& results);
std::string statistics_markdown(const std::vector<StudyRunResult>& results);

}  // namespace usv
