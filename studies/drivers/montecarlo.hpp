#pragma once
// montecarlo: N realizations of the disturbance (seeds first .. first + N - 1 of a seed key)
// for one controller (its plan: plan_montecarlo, studies/drivers/study_plans.hpp). Writes what a sweep over the seed writes, plus statistics.csv and
// statistics.md: per DOF the settled fraction with its 95% interval, the settling times of the
// settled runs and the Kaplan-Meier median over all runs; then the mean with its 95% interval,
// standard deviation, quantiles and extremes of every other metric over the completed runs; and
// envelope.csv, the error envelope over the realizations (studies/reports/error_envelope.hpp), from
// each run's errors.csv (output.errors, on unless the config or a --set turns it off).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/reports/bootstrap.hpp"
#include "usvtrack/studies/reports/statistics.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"

namespace usv {

// What a Monte Carlo study keeps of its runs for its statistics: every numeric column of
// studies/records/result_fields.hpp over the completed runs (exact quantiles need the whole sample, 8
// bytes per column and realization), and per DOF the settling times as observed or censored
// (censored at t_end - settling_hold, the latest settling a run could have confirmed).
class MetricSamples {
 public:
  MetricSamples();
  void add(const StudyRunResult& result);

  enum class Kind { value, flag, settling_time };
  struct Row {
    std::string metric;
    Kind kind = Kind::value;
    std::size_t runs = 0;                 // completed runs
    std::size_t defined = 0;              // runs where the value is defined (value, flag) or settled
    std::optional<Proportion> fraction;   // flag: true among defined; settling_time: settled among runs
    SampleStatistics values;              // value; settling_time: of the settled runs only (describe_within
                                          // by the field's range, each metric its own bootstrap stream)
    std::optional<KaplanMeier> survival;  // settling_time
  };
  // Settling rows first (x, y, psi, overall), then the other columns in field order; a column
  // with one value over every completed run (duration, the band, T) is not a row but listed in
  // constants().
  std::vector<Row> rows() const;
  std::vector<std::pair<std::string, double>> constants() const;
  std::size_t runs() const { return runs_; }
  std::size_t completed() const { return completed_; }

 private:
  struct Sample {
    std::string name;
    bool flag = false;
    FieldRange range = FieldRange::real;  // chooses the interval of its mean
    std::vector<double> values;
  };
  std::vector<Sample> columns_;
  std::array<std::vector<CensoredTime>, 4> settling_;  // x, y, psi, overall
  std::size_t runs_ = 0, completed_ = 0;
};

std::string statistics_csv(const MetricSamples& samples);
// statistics.csv's columns and its rows' cells, for a table that puts columns before them (an ensemble's controller).
std::vector<std::string> statistics_columns();
std::vector<std::vector<std::string>> statistics_cells(const MetricSamples& samples);
std::string statistics_markdown(const MetricSamples& samples);

// What a sweep over the seed writes (SweepTables), then statistics.csv, statistics.md and
// envelope.csv from the realizations. The plan is plan_montecarlo's (studies/drivers/study_plans.hpp).
class MonteCarloTables : public SweepTables {
 public:
  explicit MonteCarloTables(const StudyPlan& plan) : SweepTables(plan) {}
  void add(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result) override;
  void finish() override;
  void report(std::ostream& out, const StudyTally& tally) const override;

 private:
  MetricSamples samples_;
};

}  // namespace usv
