#pragma once
// Statistics of a metric over the runs of a Monte Carlo study, with their uncertainty: sample
// statistics with an interval of the mean that stays inside the values the metric can take
// (Student's t for any real, the bootstrap for a non-negative quantity or a fraction in [0, 1]),
// proportions with a Wilson score interval, and the Kaplan-Meier estimate of a right-censored time
// (a settling time not reached by the end of a run).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "usvtrack/studies/records/result_fields.hpp"

namespace usv {

inline constexpr double confidence_level = 0.95;

// How an interval was made: statistics.csv's interval_method.
enum class IntervalMethod { none, student_t, bca, percentile, wilson };
const char* to_string(IntervalMethod method);  // "", "student_t", "bca", "percentile", "wilson"

struct SampleStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // with Bessel's correction (n - 1); 0 for one sample
  // The 95% interval of the mean; undefined for n < 2. Student's t: mean -+ t_{0.975, n-1} s / sqrt(n);
  // the bootstrap (describe_within): BCa, or the percentile interval where BCa is undefined.
  std::optional<double> mean_low, mean_high;
  IntervalMethod interval_method = IntervalMethod::none;
  std::size_t resamples = 0;  // the bootstrap's; 0 for Student's t
  double min = 0.0, q05 = 0.0, q25 = 0.0, median = 0.0, q75 = 0.0, q95 = 0.0, max = 0.0;
};

// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics
// (position p (n - 1) in the sorted sample). sorted must be non-empty and ascending.
double quantile(const std::vector<double>& sorted, double p);

// Statistics of the values (any order), the mean's interval Student's t. An empty sample gives count = 0.
SampleStatistics describe(std::vector<double> values);

// The same, the mean's interval chosen by the range of the values: Student's t for a real, which
// can run past any bound; for a non-negative quantity or a fraction, whose Student-t interval can
// leave the range (below 0 for a fraction that is mostly 0), the BCa bootstrap of the mean from
// `resamples` resamples of the stream `seed` (studies/reports/bootstrap.hpp), whose ends are means
// of resamples and so inside the range.
SampleStatistics describe_within(std::vector<double> values, FieldRange range, std::uint64_t seed,
                                 std::size_t resamples);

// The two-sided 1 - alpha quantile of Student's t with `dof` degrees of freedom (t_{0.975, dof} for 95%).
double student_t_quantile(double level, std::size_t dof);

struct Proportion {
  std::size_t successes = 0, trials = 0;
  double fraction = 0.0;          // successes / trials (0 without trials)
  double low = 0.0, high = 1.0;   // the 95% Wilson score interval
};
// The Wilson score interval: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z = 1.96.
Proportion wilson_interval(std::size_t successes, std::size_t trials);

// A time that is either observed (the event happened then) or right-censored (it had not
// happened by then).
struct CensoredTime {
  double time = 0.0;
  bool observed = false;
};

struct KaplanMeier {
  std::size_t observed = 0, censored = 0;
  // The smallest t with S(t) <= 1/2; empty when fewer than half the events are seen.
  std::optional<double> median;
  // The estimated probability that the event has happened by the largest observed or censored time.
  double fraction_by_last = 0.0;
};
// The product-limit estimate S(t) = prod over event times t_i <= t of (1 - d_i / n_i), with the runs
// censored at a time counted at risk up to and including it.
KaplanMeier kaplan_meier(std::vector<CensoredTime> times);

}  // namespace usv
