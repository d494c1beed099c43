#include "usvtrack/studies/reports/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>

#include "usvtrack/studies/reports/statistics.hpp"

namespace usv {

namespace {

double normal_cdf(double z) { return boost::math::cdf(boost::math::normal(), z); }
double normal_quantile(double p) { return boost::math::quantile(boost::math::normal(), p); }

BootstrapInterval percentile(const std::vector<double>& sorted, double level) {
  BootstrapInterval out;
  out.method = BootstrapMethod::percentile;
  out.resamples = sorted.size();
  out.low = quantile(sorted, 0.5 - 0.5 * level);
  out.high = quantile(sorted, 0.5 + 0.5 * level);
  return out;
}

}  // namespace

std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint64_t derived_seed(std::uint64_t seed, std::string_view label) {
  // The label's hash mixed with the seed by one splitmix64 step, so nearby seeds give unrelated streams.
  std::uint64_t z = stable_hash(label) ^ (seed + 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::size_t ResampleStream::index(std::size_t n) {
  const std::uint64_t range = n;
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);  // a multiple of n
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return static_cast<std::size_t>(x % range);
}

const char* to_string(BootstrapMethod method) { return method == BootstrapMethod::bca ? "bca" : "percentile"; }

double jackknife_acceleration(const std::vector<double>& jackknife) {
  double mean = 0.0;
  for (double j : jackknife) mean += j;
  mean /= static_cast<double>(jackknife.size());
  double squares = 0.0, cubes = 0.0;
  for (double j : jackknife) {
    const double d = mean - j;
    squares += d * d;
    cubes += d * d * d;
  }
  if (!(squares > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return cubes / (6.0 * std::pow(squares, 1.5));
}

BootstrapInterval bootstrap_interval(std::vector<double> replicates, double estimate,
                                     const std::vector<double>& jackknife, double level) {
  std::sort(replicates.begin(), replicates.end());
  const double b = static_cast<double>(replicates.size());
  const auto below = std::lower_bound(replicates.begin(), replicates.end(), estimate) - replicates.begin();
  const auto not_above = std::upper_bound(replicates.begin(), replicates.end(), estimate) - replicates.begin();
  const double share = (static_cast<double>(below) + 0.5 * static_cast<double>(not_above - below)) / b;
  const double a = jackknife_acceleration(jackknife);
  if (!(share > 0.0 && share < 1.0) || !std::isfinite(a)) return percentile(replicates, level);
  const double z0 = normal_quantile(share);
  double ends[2];
  const double tails[2] = {0.5 - 0.5 * level, 0.5 + 0.5 * level};
  for (int k = 0; k < 2; ++k) {
    const double zq = z0 + normal_quantile(tails[k]);
    const double denominator = 1.0 - a * zq;
    if (!(denominator > 0.0)) return percentile(replicates, level);
    ends[k] = quantile(replicates, normal_cdf(z0 + zq / denominator));
  }
  BootstrapInterval out;
  out.method = BootstrapMethod::bca;
  out.resamples = replicates.size();
  out.low = ends[0];
  out.high = ends[1];
  return out;
}

BootstrapInterval bootstrap_mean_interval(const std::vector<double>& values, double level, std::size_t resamples,
                                          std::uint64_t seed) {
  const std::size_t n = values.size();
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / static_cast<double>(n);
  std::vector<double> jackknife(n);  // the mean without value i
  for (std::size_t i = 0; i < n; ++i) jackknife[i] = (sum - values[i]) / static_cast<double>(n - 1);
  ResampleStream stream(seed);
  std::vector<double> replicates(resamples);
  for (auto& r : replicates) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += values[stream.index(n)];
    r = s / static_cast<double>(n);
  }
  BootstrapInterval out = bootstrap_interval(std::move(replicates), mean, jackknife, level);
  // A sum of resampled values rounds, so a mean can leave the values' range by an ulp; it cannot truly.
  const auto [least, largest] = std::minmax_element(values.begin(), values.end());
  out.low = std::clamp(out.low, *least, *largest);
  out.high = std::clamp(out.high, *least, *largest);
  return out;
}

BootstrapInterval bootstrap_percentile_interval(std::size_t count,
                                                const std::function<double(const std::vector<std::size_t>&)>& statistic,
                                                double level, std::size_t resamples, std::uint64_t seed) {
  ResampleStream stream(seed);
  std::vector<std::size_t> indices(count);
  std::vector<double> replicates;
  replicates.reserve(resamples);
  for (std::size_t b = 0; b < resamples; ++b) {
    for (auto& i : indices) i = stream.index(count);
    const double r = statistic(indices);
    if (std::isfinite(r)) replicates.push_back(r);
  }
  if (replicates.empty()) {
    BootstrapInterval out;
    out.low = out.high = std::numeric_limits<double>::quiet_NaN();
    out.resamples = resamples;
    return out;
  }
  std::sort(replicates.begin(), replicates.end());
  BootstrapInterval out = percentile(replicates, level);
  out.resamples = resamples;
  return out;
}

}  // namespace usv
