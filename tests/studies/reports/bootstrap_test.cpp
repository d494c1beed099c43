// The bootstrap's resamples and intervals (studies/reports/bootstrap.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "usvtrack/studies/reports/bootstrap.hpp"
#include "usvtrack/studies/reports/statistics.hpp"

using namespace usv;

namespace {

double unit(std::mt19937_64& engine) { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; }

// n draws of the exponential distribution of mean 1 (skewed, non-negative).
std::vector<double> exponential(std::mt19937_64& engine, std::size_t n) {
  std::vector<double> v(n);
  for (auto& x : v) x = -std::log(unit(engine));
  return v;
}

}  // namespace

TEST_CASE("resampled indices are the same from the same seed and cover every index uniformly") {
  ResampleStream a(42), b(42), c(43);
  std::vector<std::size_t> counts(7, 0);
  bool differs = false;
  for (int i = 0; i < 70000; ++i) {
    const std::size_t k = a.index(7);
    REQUIRE(k == b.index(7));
    differs = differs || k != c.index(7);
    ++counts[k];
  }
  CHECK(differs);
  for (std::size_t k : counts) CHECK(std::abs(static_cast<double>(k) - 10000.0) < 500.0);  // 5.4 sigma (seed 42: 4.4)
  // The first words of std::mt19937_64(42) are fixed by the standard, so are these indices.
  ResampleStream fixed(42);
  std::mt19937_64 engine(42);
  CHECK(fixed.index(1000) == engine() % 1000);
}

TEST_CASE("derived seeds differ by label and by seed and are the same in every build") {
  CHECK(stable_hash("") == 0xcbf29ce484222325ull);  // FNV-1a's offset basis
  CHECK(stable_hash("a") == 0xaf63dc4c8601ec8cull);  // FNV-1a's published value for "a"
  CHECK(derived_seed(1, "iae_x") != derived_seed(1, "iae_y"));
  CHECK(derived_seed(1, "iae_x") != derived_seed(2, "iae_x"));
  CHECK(derived_seed(1, "iae_x") == derived_seed(1, "iae_x"));
}

TEST_CASE("a constant sample gives a zero-width interval at its value") {
  const std::vector<double> values(25, 0.375);
  const BootstrapInterval i = bootstrap_mean_interval(values, 0.95, 500, 1);
  CHECK(i.low == 0.375);
  CHECK(i.high == 0.375);
  CHECK(i.method == BootstrapMethod::percentile);  // the acceleration is undefined
  CHECK(i.resamples == 500);
  CHECK(std::isnan(jackknife_acceleration(std::vector<double>(5, 2.0))));
}

TEST_CASE("the interval of a non-negative sample stays non-negative where Student's t runs below zero") {
  // Mostly zeros and one small value: a saturated fraction that is rarely above zero.
  std::vector<double> values(40, 0.0);
  values[3] = 4.5e-3;
  const SampleStatistics t = describe(values);
  REQUIRE(t.mean_low);
  CHECK(*t.mean_low < 0.0);  // the class of failure
  const BootstrapInterval i = bootstrap_mean_interval(values, 0.95, 2000, 7);
  CHECK(i.low >= 0.0);
  CHECK(i.high <= 4.5e-3);
  CHECK(i.low <= t.mean);
  CHECK(i.high >= t.mean);
}

TEST_CASE("the same values and seed and resamples give the same interval and another seed a close one") {
  std::mt19937_64 engine(3);
  const auto values = exponential(engine, 50);
  const BootstrapInterval a = bootstrap_mean_interval(values, 0.95, 1000, 11);
  const BootstrapInterval b = bootstrap_mean_interval(values, 0.95, 1000, 11);
  const BootstrapInterval c = bootstrap_mean_interval(values, 0.95, 1000, 12);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK(a.method == BootstrapMethod::bca);
  CHECK(c.low == Approx(a.low).epsilon(0.05));
  CHECK(c.high == Approx(a.high).epsilon(0.05));
}

TEST_CASE("BCa and the percentile interval agree closely on a symmetric sample") {
  // Symmetric about 5: the bias correction and the acceleration are near zero.
  std::vector<double> values;
  for (int k = 0; k < 41; ++k) values.push_back(5.0 + 0.1 * (k - 20));
  const BootstrapInterval bca = bootstrap_mean_interval(values, 0.95, 4000, 5);
  CHECK(bca.method == BootstrapMethod::bca);
  CHECK(std::abs(jackknife_acceleration({1.0, 2.0, 3.0})) < 1e-12);
  const auto mean = [&](const std::vector<std::size_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += values[i];
    return s / static_cast<double>(idx.size());
  };
  const BootstrapInterval pct = bootstrap_percentile_interval(values.size(), mean, 0.95, 4000, 5);
  CHECK(pct.method == BootstrapMethod::percentile);
  const double width = pct.high - pct.low;
  CHECK(std::abs(bca.low - pct.low) < 0.03 * width);
  CHECK(std::abs(bca.high - pct.high) < 0.03 * width);
  // And both near the normal theory: mean -+ 1.96 s / sqrt(n) (s with n: the bootstrap's plug-in).
  const SampleStatistics s = describe(values);
  const double half = 1.959964 * s.standard_deviation * std::sqrt(40.0 / 41.0) / std::sqrt(41.0);
  CHECK(bca.low == Approx(5.0 - half).epsilon(0.01));
  CHECK(bca.high == Approx(5.0 + half).epsilon(0.01));
}

TEST_CASE("BCa leans the interval of a skewed sample's mean to the right and covers the true mean about 95% of the time") {
  std::mt19937_64 engine(2026);
  const int trials = 300;
  int covered = 0, leaning = 0;
  for (int t = 0; t < trials; ++t) {
    const auto values = exponential(engine, 30);
    double mean = 0.0;
    for (double v : values) mean += v / 30.0;
    const BootstrapInterval i = bootstrap_mean_interval(values, 0.95, 400, 100 + static_cast<std::uint64_t>(t));
    covered += i.low <= 1.0 && 1.0 <= i.high;
    leaning += (i.high - mean) > (mean - i.low);
  }
  // Binomial(300, 0.95) has sd 3.8 trials; BCa at n = 30 on an exponential covers about 93%.
  CHECK(covered >= static_cast<int>(0.88 * trials));
  CHECK(covered <= static_cast<int>(0.99 * trials));
  CHECK(leaning >= static_cast<int>(0.9 * trials));
}

TEST_CASE("a percentile interval leaves out replicates that are not finite") {
  const auto ratio = [](const std::vector<std::size_t>& idx) { return idx[0] == 0 ? std::nan("") : 1.0; };
  const BootstrapInterval i = bootstrap_percentile_interval(3, ratio, 0.95, 300, 1);
  CHECK(i.low == 1.0);
  CHECK(i.high == 1.0);
  const BootstrapInterval none =
      bootstrap_percentile_interval(2, [](const std::vector<std::size_t>&) { return std::nan(""); }, 0.95, 10, 1);
  CHECK(std::isnan(none.low));
}
