#pragma once
// The per-run metric columns shared by metrics.csv, runs.csv and the statistics of a Monte
// Carlo study, CSV quoting, and the Markdown tables in the layout of the paper's Tables 2-5.
#include <optional>
#include <string>
#include <vector>

#include "studies/study/study_runner.hpp"

namespace usv {

// Column names of the metrics of one run, in order: status, reason, then the numbers.
std::vector<std::string> metric_columns();
// The cells of those columns (numbers in their shortest exact form, empty when undefined).
std::vector<std::string> metric_cells(const StudyRunResult& result);
// The numeric metric columns (every column but status and reason) with their values, for
// statistics. An undefined value (a DOF that did not converge) is nullopt.
std::vector<std::pair<std::string, std::optional<double>>> numeric_metrics(const StudyRunResult& result);

std::string csv_field(const std::string& text);  // quoted when it holds , " or a line break
std::string csv_line(const std::vector<std::string>& cells);

// timings.csv: run index, label and wall-clock seconds (the only non-deterministic numbers),
// a header line and one line per run.
std::string timings_header();
std::string timings_row(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result);

// A Markdown table: header row, alignment row, body rows.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// A number for a Markdown table, to `digits` decimals ("-" when undefined).
std::string fixed(std::optional<double> value, int digits = 4);

}  // namespace usv
