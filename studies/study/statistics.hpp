#pragma once
// Sample statistics of a metric over the runs of a Monte Carlo study.
#include <cstddef>
#include <vector>

namespace usv {

struct SampleStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // with Bessel's correction (n - 1); 0 for one sample
  double min = 0.0, q05 = 0.0, q25 = 0.0, median = 0.0, q75 = 0.0, q95 = 0.0, max = 0.0;
};

// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics
// (position p (n - 1) in the sorted sample). sorted must be non-empty and ascending.
double quantile(const std::vector<double>& sorted, double p);

// Statistics of the values (any order). An empty sample gives count = 0.
SampleStatistics describe(std::vector<double> values);

}  // namespace usv
