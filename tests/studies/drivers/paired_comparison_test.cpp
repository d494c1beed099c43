#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/paired_comparison.hpp"

using namespace usv;

namespace {

StudyRunResult run_with_iae(double x, double y = 1.0) {
  StudyRunResult r;
  r.status = RunStatus::completed;
  r.metrics.iae = Vec3(x, y, 1.0);
  return r;
}

// Members whose conditions spread IAE_x widely (1 to 10), A always 20% below B on the same member:
// unpaired, the spread would hide the difference; paired, it is exact.
PairedSamples spread_members(std::size_t n) {
  PairedSamples s({"a", "b"});
  for (std::size_t i = 0; i < n; ++i) {
    const double b = 1.0 + 9.0 * static_cast<double>(i) / static_cast<double>(n - 1);
    s.add(i, 0, run_with_iae(0.8 * b));
    s.add(i, 1, run_with_iae(b));
  }
  return s;
}

const PairedMetric& metric_row(const std::vector<PairedMetric>& rows, const std::string& metric) {
  for (const auto& r : rows)
    if (r.metric == metric) return r;
  FAIL("no row " << metric);
  return rows.front();
}

}  // namespace

TEST_CASE("paired differences, ratios and wins pair the controllers by member") {
  const PairedSamples s = spread_members(10);
  const auto rows = paired_comparisons(s);
  const PairedMetric& x = metric_row(rows, "iae_x");
  CHECK(x.a == "a");
  CHECK(x.b == "b");
  CHECK(x.pairs == 10);
  CHECK(x.ratio.mean == Approx(0.8));
  CHECK(*x.ratio.mean_high - *x.ratio.mean_low < 1e-9);  // the same ratio on every member
  CHECK(x.reduction.mean == Approx(20.0));
  CHECK(x.difference.mean < 0.0);
  CHECK(x.wins.successes == 10);
  CHECK(x.wins.low > 0.65);  // Wilson's interval of 10 of 10
  // IAE_y is the same for both on every member: a constant, not a comparison.
  for (const auto& r : rows) CHECK(r.metric != "iae_y");
}

TEST_CASE("a paired claim holds, is violated or is inconclusive by the interval of the mean reduction") {
  const PairedSamples s = spread_members(10);
  const std::vector<std::string> labels{"a", "b"};
  const auto judge = [&](const std::string& text) {
    return judge_paired_claim(s, parse_paired_claim(text, labels, paired_metric_names(), "--claim")).verdict;
  };
  CHECK(judge("a reduces iae_x by at least 10% against b") == Verdict::holds);
  CHECK(judge("a reduces iae_x by at least 30%") == Verdict::violated);
  CHECK(judge("b reduces iae_x by at least 0% against a") == Verdict::violated);

  // A reduction of 20% on average that varies from member to member: 20% is inside its interval.
  PairedSamples noisy({"a", "b"});
  for (std::size_t i = 0; i < 6; ++i) {
    noisy.add(i, 0, run_with_iae(i % 2 ? 0.6 : 1.0));
    noisy.add(i, 1, run_with_iae(1.0));
  }
  CHECK(judge_paired_claim(noisy, parse_paired_claim("a reduces iae_x by at least 20%", labels, paired_metric_names(),
                                                     "--claim"))
            .verdict == Verdict::inconclusive);
}

TEST_CASE("a member where either run failed is left out of its pairs") {
  PairedSamples s({"a", "b"});
  for (std::size_t i = 0; i < 4; ++i) {
    s.add(i, 0, run_with_iae(1.0 + i));
    StudyRunResult b = run_with_iae(2.0 + i);
    if (i == 2) b.status = RunStatus::failed;
    s.add(i, 1, b);
  }
  CHECK(compare_paired(s, 0, 1, *s.metric_index("iae_x")).pairs == 3);
}

TEST_CASE("a claim that is not of the allowed form or names what the study does not hold is refused") {
  const std::vector<std::string> labels{"pt-ntsmc", "ftsmc", "ftsmc[anti_windup=conditional]"};
  const auto metrics = paired_metric_names();
  const auto refused = [&](const std::string& text, const std::string& what) {
    CHECK_THROWS_MATCHES(parse_paired_claim(text, labels, metrics, "--claim"), ConfigError,
                         Catch::Matchers::Predicate<ConfigError>([&](const ConfigError& e) {
                           const std::string m = e.what();
                           return m.find(what) != std::string::npos && m.find("allowed") != std::string::npos;
                         }, what));
  };
  refused("pt-ntsmc is better than ftsmc", "not a claim of the allowed form");
  refused("pt-ntsmc reduces iae_x by at least 10%", "'against B' is needed with 3 controllers");
  refused("pt-ntsmc reduces iae_q by at least 10% against ftsmc", "'iae_q' is not a metric column");
  refused("smc reduces iae_x by at least 10% against ftsmc", "'smc' is not among the controllers");
  refused("ftsmc reduces iae_x by at least 10% against ftsmc", "the same controller");
  refused("pt-ntsmc reduces iae_x by at least ten% against ftsmc", "'ten' is not a number");
  const PairedClaim c =
      parse_paired_claim("ftsmc[anti_windup=conditional] reduces itae_psi by at least 2.5% against ftsmc", labels,
                         metrics, "--claim");
  CHECK(c.a == "ftsmc[anti_windup=conditional]");
  CHECK(c.metric == "itae_psi");
  CHECK(c.at_least == 2.5);
}
