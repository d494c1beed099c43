#pragma once
// One run judged by one claim of the claim language (claim_formula.hpp): the run as `usvtrack run`
// makes it (execute_run, no files), its signals kept in memory (SignalRecorder), and the claim's
// robustness on them. The falsifier (studies/drivers/falsify.hpp) minimises this number; a
// counterexample's config run again with `usvtrack run` gives the same signals, so the same value.
#include <string>
#include <vector>

#include "usvtrack/studies/claims/claim_formula.hpp"
#include "usvtrack/studies/claims/formula_claims.hpp"
#include "usvtrack/studies/execution/run.hpp"

namespace usv {

class Scenario;

// The claim parsed and checked against the scenario's signal and parameter names (timeseries.csv's
// columns; T, t_end, tol_x, ... of claim_parameters). Throws ConfigError naming the claim.
CheckedFormulaClaim check_run_claim(const Scenario& scenario, const FormulaClaimSpec& claim);

struct ClaimRun {
  RunStatus status = RunStatus::not_run;
  std::string reason;     // why the run failed
  Robustness robustness;  // over the samples the run reached
};

// Runs the scenario and evaluates the claim (check_run_claim first). t_end is where the run ended.
ClaimRun run_claim(const Scenario& scenario, const CheckedFormulaClaim& claim);

// The claim's robustness on a run's timeseries.csv (as `usvtrack run` writes it: every number in
// its shortest exact text), with the parameters of the scenario the run was made from.
Robustness timeseries_claim_robustness(const std::string& timeseries_csv, const Scenario& scenario,
                                       const CheckedFormulaClaim& claim);

}  // namespace usv
