#pragma once
// Global sensitivity: the first-order and total Sobol indices of a quantity with respect to each of
// k inputs, from the values of Saltelli's design (Saltelli et al. 2010): N base points, each with
// f(A), f(B) and f(A_B^i) for the k mixes A_B^i (A with its column i taken from B). With V the
// variance of f over the points of A and B together,
//   first order S_i = mean of (f(B) - m) (f(A_B^i) - f(A)) / V    (Saltelli 2010; m the mean of f
//                                                                  over A and B, which leaves its
//                                                                  expectation and cuts its noise),
//   total      ST_i = mean of (f(A) - f(A_B^i))^2 / (2 V)         (Jansen 1999),
// each with the percentile bootstrap interval over the base points (studies/reports/bootstrap.hpp),
// so that a user can tell which input moves the quantity most, and by how much, within its noise.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace usv {

// The values at one base point; an undefined value (a failed run, an empty metric) as nullopt.
struct SaltelliPoint {
  std::optional<double> a, b;
  std::vector<std::optional<double>> mixed;  // f(A_B^i), i = 0..k-1
};

struct SobolIndex {
  std::size_t points = 0;   // base points where f(A), f(B) and f(A_B^i) are all defined
  double variance = 0.0;    // V over those points' f(A) and f(B)
  // Empty with fewer than 2 points or V = 0 (the interval also when no resample has a variance).
  std::optional<double> first, first_low, first_high;
  std::optional<double> total, total_low, total_high;
  std::size_t resamples = 0;
};

// The indices of input i (0 <= i < k) over the points, with `level` percentile bootstrap intervals
// from `resamples` resamples of the points drawn from the stream `seed`.
SobolIndex sobol_index(const std::vector<SaltelliPoint>& points, std::size_t input, double level,
                       std::size_t resamples, std::uint64_t seed);

}  // namespace usv
