#pragma once
// The bootstrap: resamples drawn reproducibly from a seed, and the intervals made from their
// replicates (BCa, with the percentile interval where BCa is undefined). Pure functions of their
// arguments: the same values, seed and number of resamples give the same interval on every machine
// (std::mt19937_64's output is fixed by the C++ standard, and the index draw is this file's own, not
// a distribution object of the standard library, whose algorithm each library chooses), so a
// study's statistics, computed after its runs, do not depend on --jobs or the MPI ranks.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <string_view>
#include <vector>

namespace usv {

inline constexpr std::size_t default_bootstrap_resamples = 2000;
// The seed of the statistics' bootstrap; each statistic resamples from a stream of its own
// (derived_seed), so one interval does not depend on which others are computed, or in what order.
inline constexpr std::uint64_t default_bootstrap_seed = 1;

// 64-bit FNV-1a of the bytes: the same in every build (std::hash is not).
std::uint64_t stable_hash(std::string_view text);
// The seed of the stream labelled `label` (a metric's name) under `seed`.
std::uint64_t derived_seed(std::uint64_t seed, std::string_view label);

// Indices uniform in [0, n), by rejection from the engine's 64-bit words (no modulo bias).
class ResampleStream {
 public:
  explicit ResampleStream(std::uint64_t seed) : engine_(seed) {}
  std::size_t index(std::size_t n);  // n >= 1

 private:
  std::mt19937_64 engine_;
};

enum class BootstrapMethod {
  bca,         // bias-corrected and accelerated (Efron 1987)
  percentile,  // the replicates' quantiles at (1 -+ level) / 2: where BCa is undefined
};
const char* to_string(BootstrapMethod method);  // "bca", "percentile"

struct BootstrapInterval {
  double low = 0.0, high = 0.0;
  BootstrapMethod method = BootstrapMethod::percentile;
  std::size_t resamples = 0;
};

// The BCa acceleration from a statistic's jackknife values (the statistic with each observation
// left out in turn): sum (J - J_i)^3 / (6 (sum (J - J_i)^2)^(3/2)), J their mean; NaN when they are
// all equal.
double jackknife_acceleration(const std::vector<double>& jackknife);

// The two-sided `level` interval from a statistic's bootstrap replicates, its estimate on the
// sample and its jackknife values. BCa reads the replicates' quantiles (linear interpolation,
// studies/reports/statistics.hpp) at Phi(z0 + (z0 + z_q) / (1 - a (z0 + z_q))) for z_q the normal
// quantiles of (1 -+ level) / 2, with z0 = Phi^-1(the fraction of replicates below the estimate,
// ties counted half) and a the jackknife acceleration. Where BCa is undefined (every replicate on
// one side of the estimate, a undefined, or 1 - a (z0 + z_q) <= 0) the percentile interval is given.
// The replicates must be non-empty and finite.
BootstrapInterval bootstrap_interval(std::vector<double> replicates, double estimate,
                                     const std::vector<double>& jackknife, double level);

// The `level` interval of the mean of values (at least 2, finite) from `resamples` resamples with
// replacement drawn from ResampleStream(seed). Both ends are quantiles of means of resamples, so they
// lie between the least and the largest value: inside any range the values lie in.
BootstrapInterval bootstrap_mean_interval(const std::vector<double>& values, double level, std::size_t resamples,
                                          std::uint64_t seed);

// The percentile interval of any statistic of `count` observations, from `resamples` resamples of
// their indices (ResampleStream(seed)); statistic(indices) is the statistic on the observations of
// those indices (repeats included). Replicates that are not finite are left out; with none left
// the interval is NaN to NaN.
BootstrapInterval bootstrap_percentile_interval(std::size_t count,
                                                const std::function<double(const std::vector<std::size_t>&)>& statistic,
                                                double level, std::size_t resamples, std::uint64_t seed);

}  // namespace usv
