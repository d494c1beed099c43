#pragma once
// Claims written in the claim language (claim_formula.hpp) and judged on a run by verify: the user's
// (--claim NAME=FORMULA, --claims FILE, the config's [claims] section, Python's claims=) and those a
// law declares of itself (Controller::claims(), docs/PLUGINS.md). Any law can have them; the claims
// of section 4 need the predefined-time manifold. Each is a ClaimResult like the paper's: holds when
// its robustness is >= 0, violated below, the margin the robustness in its signal's unit.
#include <map>
#include <string>
#include <vector>

#include "usvtrack/studies/claims/claim_formula.hpp"
#include "usvtrack/studies/claims/claims.hpp"
#include "usvtrack/studies/execution/run_signals.hpp"

namespace usv {

class Scenario;

struct FormulaClaimSpec {
  std::string name, formula;
  std::string origin;  // "--claim", "file.ini:14", "controller 'pd'", "claims= of verify()"
};

// The claims the scenario's controller declares, with its name as their origin.
std::vector<FormulaClaimSpec> controller_claims(const Scenario& scenario);

// A claims file: NAME = FORMULA lines ('#' or ';' starts a comment, as in a config). ConfigError
// naming the file and line for a malformed one.
std::vector<FormulaClaimSpec> read_claims_file(const std::string& path);

// The named numbers a formula may use: t0, t_end (the span's end, the run's end once it ran), each
// time event of the law by name and T (the law's settling bound: its time event with the role
// settling_bound whatever its name, else the report's number "predefined_time"), tol_x, tol_y, tol_psi (the convergence band), and each number the
// controller reports (one number by its name, three as NAME_x, NAME_y, NAME_psi).
std::map<std::string, double> claim_parameters(const Scenario& scenario);

// The claims parsed and checked against the names of the run before it runs: each name once (and
// none of section 4's families: theorem1, lyapunov, ...), every signal and parameter known.
// ConfigError names the claim and its origin.
struct CheckedFormulaClaim {
  FormulaClaimSpec spec;
  ClaimFormula formula;
};
std::vector<CheckedFormulaClaim> check_formula_claims(const std::vector<FormulaClaimSpec>& specs,
                                                      const std::vector<std::string>& signals,
                                                      const std::map<std::string, double>& parameters);

// The run's signals by name: the columns recorded (timeseries.csv's, and verify's section-4 columns
// for a law on the manifold), each a vector over the samples' times.
ClaimSignals claim_signals(const std::vector<SignalColumn>& columns, const std::vector<std::vector<double>>& values,
                           std::map<std::string, double> parameters);

// The claim judged on the run: robustness >= 0 holds (+inf: holds vacuously, no sample to test),
// < 0 violated; a run that ended early gives "not reached" to a claim that held up to there.
ClaimResult judge_formula_claim(const CheckedFormulaClaim& claim, const ClaimSignals& signals, bool completed);

}  // namespace usv
