#pragma once
// The global sensitivity of an ensemble of Saltelli's design (studies/drivers/ensemble_design.hpp):
// per controller, every metric column that is not a flag (iae_x, control_energy_N, steps, ...) and
// every drawn key, the first-order and total Sobol indices with their 95% percentile bootstrap
// intervals (studies/reports/sobol_indices.hpp), so that one can ask which drawn key moves a metric
// most. Written to sensitivity.csv and sensitivity.md.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/studies/drivers/paired_comparison.hpp"
#include "usvtrack/studies/reports/sobol_indices.hpp"

namespace usv {

class SensitivitySamples {
 public:
  // `keys` the drawn names (the design's dimensions, in order), `base_points` N.
  SensitivitySamples(std::vector<std::string> labels, std::vector<std::string> keys, std::size_t base_points);
  // Member m's run for controller c (m = j (k + 2) + r: A_j, B_j, then A_B^i_j).
  void add(std::size_t member, std::size_t controller, const StudyRunResult& result);

  struct Row {
    std::string variant, metric, key;
    SobolIndex index;
  };
  // Per controller, metric and key, in that order; a metric with one value over every run of a
  // controller has no variance and no rows.
  std::vector<Row> rows() const;
  std::size_t base_points() const { return base_points_; }
  const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::vector<std::string> labels_, keys_, metrics_;
  std::vector<bool> flags_;
  std::size_t base_points_;
  std::vector<std::vector<MetricRow>> values_;  // [controller][member]
};

std::vector<std::string> sensitivity_columns();
std::string sensitivity_csv(const SensitivitySamples& samples);
std::string sensitivity_markdown(const SensitivitySamples& samples);

}  // namespace usv
