#pragma once
// The per-run columns shared by metrics.csv, runs.csv and the statistics of a Monte Carlo study
// (the fields of studies/records/result_fields.hpp), CSV cells that load anywhere, and the Markdown
// tables in the layout of the paper's Tables 2-5.
//
// Every CSV table usvtrack writes loads with Python's csv module and pandas as it is: one value
// per cell, a 3-vector as three columns, a text quoted as RFC 4180 has it when it holds a ',', a
// '"' or a line break (studies/storage/csv_text.hpp), an undefined value an empty cell, a flag 1
// or 0. docs/OUTPUTS.md lists the columns.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"

namespace usv {

// The result columns of a table, in order: status, reason, controller, the metrics, t_final,
// steps, rhs_evals.
std::vector<std::string> metric_columns();
// The cells of those columns. A failed run's metrics are empty (what it integrated before it
// failed is not a result); its t_final, steps and rhs_evals are kept.
std::vector<std::string> metric_cells(const StudyRunResult& result);
// The numeric columns (all but the texts) with their values, for statistics: flags as 1 or 0,
// an undefined value (a DOF that did not settle, a failed run's metrics) nullopt.
std::vector<std::pair<std::string, std::optional<double>>> numeric_metrics(const StudyRunResult& result);

// The columns of a config key in a table: the key, or key.<component> per component of a
// 3-vector (initial.eta.x, initial.eta.y, initial.eta.psi).
std::vector<std::string> parameter_columns(const std::string& key, const ParameterSchema& schema);
// The cells of a value of that key: numbers evaluated ("-pi/6" as -0.5235987755982988), a flag
// as 1 or 0, other texts as they are (csv_line quotes them).
std::vector<std::string> parameter_cells(const std::string& key, const std::string& value,
                                         const ParameterSchema& schema);

// timings.csv: run index, label and wall-clock seconds (the only non-deterministic numbers),
// a header line and one line per run.
std::string timings_header();
std::string timings_row(std::size_t index, const StudyRunSpec& spec, const StudyRunResult& result);

// A Markdown table: header row, alignment row, body rows.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// A number for a Markdown table, to `digits` decimals ("-" when undefined).
std::string fixed(std::optional<double> value, int digits = 4);

}  // namespace usv
