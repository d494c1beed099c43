// Statistics of a Monte Carlo study: sample statistics, intervals, Kaplan-Meier (studies/reports/statistics.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "usvtrack/studies/reports/statistics.hpp"

using namespace usv;

TEST_CASE("quantiles interpolate linearly between order statistics") {
  const std::vector<double> sorted{1, 2, 3, 4, 5};
  CHECK(quantile(sorted, 0.0) == 1.0);
  CHECK(quantile(sorted, 1.0) == 5.0);
  CHECK(quantile(sorted, 0.5) == 3.0);
  CHECK(quantile(sorted, 0.25) == 2.0);
  CHECK(quantile(sorted, 0.1) == Approx(1.4));  // position 0.4 between 1 and 2
  CHECK(quantile({7.0}, 0.95) == 7.0);
}

TEST_CASE("the sample statistics are the mean, the n - 1 standard deviation and the order statistics") {
  const SampleStatistics s = describe({4, 2, 8, 6});
  CHECK(s.count == 4);
  CHECK(s.mean == Approx(5.0));
  CHECK(s.standard_deviation == Approx(std::sqrt(20.0 / 3.0)));  // squares 1+9+9+1 over n - 1
  CHECK(s.min == 2.0);
  CHECK(s.max == 8.0);
  CHECK(s.median == Approx(5.0));
  CHECK(describe({}).count == 0);
  CHECK(describe({3.0}).standard_deviation == 0.0);
  // A large common offset does not destroy the spread.
  CHECK(describe({1e9 + 1, 1e9 + 3}).standard_deviation == Approx(std::sqrt(2.0)));
}

TEST_CASE("the interval of the mean is mean -+ t_{0.975, n-1} s / sqrt(n) with Student's t") {
  // Tabulated t_{0.975}: 12.706 (1 dof), 2.776 (4), 2.045 (29); the normal 1.960 in the limit.
  CHECK(student_t_quantile(0.95, 1) == Approx(12.7062).epsilon(1e-5));
  CHECK(student_t_quantile(0.95, 4) == Approx(2.7764).epsilon(1e-4));
  CHECK(student_t_quantile(0.95, 29) == Approx(2.0452).epsilon(1e-4));
  CHECK(student_t_quantile(0.95, 100000) == Approx(1.95996).epsilon(1e-4));
  const SampleStatistics s = describe({4, 2, 8, 6, 5});
  REQUIRE(s.mean_low);
  const double half = 2.7764451051977987 * s.standard_deviation / std::sqrt(5.0);
  CHECK(*s.mean_low == Approx(s.mean - half).epsilon(1e-12));
  CHECK(*s.mean_high == Approx(s.mean + half).epsilon(1e-12));
  CHECK_FALSE(describe({3.0}).mean_low);  // one sample: no interval
}

TEST_CASE("the Wilson interval of a proportion contains it, stays in [0, 1] and matches the closed form") {
  // 7 of 20: p = 0.35, z = 1.96: centre (0.35 + 0.096) / 1.192, half-width 1.96 sqrt(0.011375 + 0.0024) / 1.192
  const Proportion p = wilson_interval(7, 20);
  CHECK(p.fraction == Approx(0.35));
  CHECK(p.low == Approx(0.1812).epsilon(1e-3));
  CHECK(p.high == Approx(0.5671).epsilon(1e-3));
  const Proportion none = wilson_interval(0, 12), all = wilson_interval(12, 12);
  CHECK(none.low == 0.0);
  CHECK(none.high == Approx(0.2425).epsilon(1e-3));  // 3.84 / (12 + 3.84)
  CHECK(all.high == 1.0);
  CHECK(all.low == Approx(1.0 - 0.2425).epsilon(1e-3));
  CHECK(wilson_interval(0, 0).trials == 0);
}

TEST_CASE("the Kaplan-Meier median counts censored runs as at risk up to their censoring time") {
  // Events at 1, 2, 4, 5; censored at 3 and 6 (a classic textbook sample):
  // S(1) = 5/6, S(2) = 5/6 * 4/5 = 2/3, S(4) = 2/3 * 2/3 = 4/9 <= 1/2: median 4.
  const KaplanMeier km = kaplan_meier({{1, true}, {2, true}, {3, false}, {4, true}, {5, true}, {6, false}});
  CHECK(km.observed == 4);
  CHECK(km.censored == 2);
  REQUIRE(km.median);
  CHECK(*km.median == 4.0);
  // S(5) = 4/9 * 1/2 = 2/9: 7/9 have had the event by the last time.
  CHECK(km.fraction_by_last == Approx(7.0 / 9.0));
  // Fewer than half observed: no median.
  CHECK_FALSE(kaplan_meier({{1, true}, {2, false}, {3, false}}).median);
  // Without censoring the median is the ceil(n/2)-th order statistic.
  CHECK(*kaplan_meier({{3, true}, {1, true}, {2, true}, {4, true}}).median == 2.0);
}
