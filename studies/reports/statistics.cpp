#include "usvtrack/studies/reports/statistics.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/students_t.hpp>

#include "usvtrack/studies/reports/bootstrap.hpp"

namespace usv {

namespace {
constexpr double z95 = 1.959963984540054;  // the 0.975 quantile of the standard normal
}

const char* to_string(IntervalMethod method) {
  switch (method) {
    case IntervalMethod::none: return "";
    case IntervalMethod::student_t: return "student_t";
    case IntervalMethod::bca: return "bca";
    case IntervalMethod::percentile: return "percentile";
    case IntervalMethod::wilson: return "wilson";
  }
  return "";
}

double quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double weight = position - static_cast<double>(below);
  return sorted[below] + weight * (sorted[above] - sorted[below]);
}

double student_t_quantile(double level, std::size_t dof) {
  const boost::math::students_t t(static_cast<double>(dof));
  return boost::math::quantile(t, 0.5 + 0.5 * level);
}

SampleStatistics describe(std::vector<double> values) {
  SampleStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  if (s.count > 1) {
    double squares = 0.0;  // two-pass form: no cancellation of large means
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.standard_deviation = std::sqrt(squares / static_cast<double>(s.count - 1));
    const double half = student_t_quantile(confidence_level, s.count - 1) * s.standard_deviation /
                        std::sqrt(static_cast<double>(s.count));
    s.mean_low = s.mean - half;
    s.mean_high = s.mean + half;
    s.interval_method = IntervalMethod::student_t;
  }
  s.min = values.front();
  s.max = values.back();
  s.q05 = quantile(values, 0.05);
  s.q25 = quantile(values, 0.25);
  s.median = quantile(values, 0.5);
  s.q75 = quantile(values, 0.75);
  s.q95 = quantile(values, 0.95);
  return s;
}

SampleStatistics describe_within(std::vector<double> values, FieldRange range, std::uint64_t seed,
                                 std::size_t resamples) {
  if (range == FieldRange::real || values.size() < 2) return describe(std::move(values));
  const BootstrapInterval interval = bootstrap_mean_interval(values, confidence_level, resamples, seed);
  SampleStatistics s = describe(std::move(values));
  s.mean_low = interval.low;
  s.mean_high = interval.high;
  s.interval_method = interval.method == BootstrapMethod::bca ? IntervalMethod::bca : IntervalMethod::percentile;
  s.resamples = interval.resamples;
  return s;
}

Proportion wilson_interval(std::size_t successes, std::size_t trials) {
  Proportion p;
  p.successes = successes;
  p.trials = trials;
  if (trials == 0) return p;
  const double n = static_cast<double>(trials), f = static_cast<double>(successes) / n, z2 = z95 * z95;
  p.fraction = f;
  const double centre = (f + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z95 * std::sqrt(f * (1.0 - f) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  p.low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  p.high = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return p;
}

KaplanMeier kaplan_meier(std::vector<CensoredTime> times) {
  KaplanMeier km;
  // At a tie an event comes before a censoring: a run censored at t was still at risk at t.
  std::sort(times.begin(), times.end(), [](const CensoredTime& a, const CensoredTime& b) {
    return a.time < b.time || (a.time == b.time && a.observed && !b.observed);
  });
  double survival = 1.0;
  std::size_t at_risk = times.size();
  for (std::size_t i = 0; i < times.size();) {
    std::size_t events = 0, leaving = 0;
    const double t = times[i].time;
    for (; i < times.size() && times[i].time == t; ++i) {
      events += times[i].observed;
      ++leaving;
    }
    km.observed += events;
    km.censored += leaving - events;
    if (events > 0) {
      survival *= 1.0 - static_cast<double>(events) / static_cast<double>(at_risk);
      if (!km.median && survival <= 0.5) km.median = t;
    }
    at_risk -= leaving;
  }
  km.fraction_by_last = 1.0 - survival;
  return km;
}

}  // namespace usv
