#include "usvtrack/studies/claims/claim_run.hpp"

#include <cstdlib>
#include <limits>
#include <map>
#include <fstream>
#include <sstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/execution/run_signals.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"

namespace usv {

namespace {

std::vector<std::string> signal_names(const Scenario& scenario) {
  std::vector<std::string> names;
  for (const auto& c : timeseries_columns(scenario)) names.push_back(c.name);
  return names;
}

}  // namespace

CheckedFormulaClaim check_run_claim(const Scenario& scenario, const FormulaClaimSpec& claim) {
  return check_formula_claims({claim}, signal_names(scenario), claim_parameters(scenario)).front();
}

ClaimRun run_claim(const Scenario& scenario, const CheckedFormulaClaim& claim) {
  SignalRecorder signals(scenario);
  RunOptions options;
  options.observers.push_back(&signals);
  const RunRecord record = execute_run(scenario, "", options);
  ClaimRun out;
  out.status = record.status;
  out.reason = record.failure_reason;
  std::map<std::string, double> parameters = claim_parameters(scenario);
  parameters["t_end"] = record.simulation.t_final;
  const ClaimSignals s = claim_signals(signals.columns(), signals.values(), std::move(parameters));
  if (!s.t.empty()) out.robustness = claim_robustness(claim.formula, s);
  else out.robustness.value = std::numeric_limits<double>::infinity();
  return out;
}

Robustness timeseries_claim_robustness(const std::string& timeseries_csv, const Scenario& scenario,
                                       const CheckedFormulaClaim& claim) {
  std::ifstream in(timeseries_csv);
  if (!in) throw IoError("cannot read '" + timeseries_csv + "'");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError("'" + timeseries_csv + "' is empty; expected timeseries.csv");
  std::vector<SignalColumn> columns;
  for (auto& name : csv_cells(line)) columns.push_back({name, ""});
  std::vector<std::vector<double>> values(columns.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = csv_cells(line);
    if (fields.size() != columns.size())
      throw ConfigError("'" + timeseries_csv + "': a row of " + std::to_string(fields.size()) + " fields under " +
                        std::to_string(columns.size()) + " columns");
    for (std::size_t c = 0; c < fields.size(); ++c) values[c].push_back(std::strtod(fields[c].c_str(), nullptr));
  }
  std::map<std::string, double> parameters = claim_parameters(scenario);
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == "t" && !values[c].empty()) parameters["t_end"] = values[c].back();
  return claim_robustness(claim.formula, claim_signals(columns, values, std::move(parameters)));
}

}  // namespace usv
