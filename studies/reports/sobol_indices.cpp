#include "usvtrack/studies/reports/sobol_indices.hpp"

#include <array>
#include <cmath>

#include "usvtrack/studies/reports/bootstrap.hpp"

namespace usv {

namespace {

struct Triple {
  double a, b, ab;
};

// {S_i, ST_i} over the triples of the given indices; NaN where the variance is 0.
std::array<double, 2> indices_of(const std::vector<Triple>& t, const std::vector<std::size_t>& which) {
  const double n = static_cast<double>(which.size());
  double mean = 0.0;
  for (auto k : which) mean += t[k].a + t[k].b;
  mean /= 2.0 * n;
  double variance = 0.0, first = 0.0, total = 0.0;
  for (auto k : which) {
    variance += (t[k].a - mean) * (t[k].a - mean) + (t[k].b - mean) * (t[k].b - mean);
    first += (t[k].b - mean) * (t[k].ab - t[k].a);  // centred: the same mean, far less noise for a large mean
    total += (t[k].a - t[k].ab) * (t[k].a - t[k].ab);
  }
  variance /= 2.0 * n - 1.0;
  if (!(variance > 0.0)) return {std::nan(""), std::nan("")};
  return {first / n / variance, total / (2.0 * n) / variance};
}

}  // namespace

SobolIndex sobol_index(const std::vector<SaltelliPoint>& points, std::size_t input, double level,
                       std::size_t resamples, std::uint64_t seed) {
  std::vector<Triple> t;
  for (const auto& p : points)
    if (p.a && p.b && input < p.mixed.size() && p.mixed[input]) t.push_back({*p.a, *p.b, *p.mixed[input]});
  SobolIndex out;
  out.points = t.size();
  if (t.size() < 2) return out;
  std::vector<std::size_t> all(t.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  double mean = 0.0;
  for (const auto& x : t) mean += x.a + x.b;
  mean /= 2.0 * static_cast<double>(t.size());
  for (const auto& x : t) out.variance += (x.a - mean) * (x.a - mean) + (x.b - mean) * (x.b - mean);
  out.variance /= 2.0 * static_cast<double>(t.size()) - 1.0;
  const auto estimate = indices_of(t, all);
  if (!std::isfinite(estimate[0])) return out;
  out.first = estimate[0];
  out.total = estimate[1];
  // One resample of the points serves both indices: the first-order's stream and the total's are the same draws.
  const auto first = bootstrap_percentile_interval(
      t.size(), [&](const std::vector<std::size_t>& which) { return indices_of(t, which)[0]; }, level, resamples, seed);
  const auto total = bootstrap_percentile_interval(
      t.size(), [&](const std::vector<std::size_t>& which) { return indices_of(t, which)[1]; }, level, resamples, seed);
  if (std::isfinite(first.low)) {
    out.first_low = first.low;
    out.first_high = first.high;
  }
  if (std::isfinite(total.low)) {
    out.total_low = total.low;
    out.total_high = total.high;
  }
  out.resamples = resamples;
  return out;
}

}  // namespace usv
