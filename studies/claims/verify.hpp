#pragma once
// `usvtrack verify`: runs a scenario through execute_run with a LyapunovRecorder among its
// observers (the run's own settling, metrics and failure handling), checks the claims of
// section 4 on the recorded trace and writes DIR/timeseries.csv (the run plus V1,
// dV1/dt, V3, dV3/dt, ||s||, ||dbar_l||, H, ...), DIR/claims.json, DIR/claims.md and, unless
// disabled, the figures of scripts/plot_claims.py. On a folder of runs it checks the
// cross-run claim (the predefined-time property).
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/claims/claims.hpp"
#include "usvtrack/studies/claims/formula_claims.hpp"
#include "usvtrack/studies/claims/cross_run.hpp"
#include "usvtrack/studies/claims/lyapunov_trace.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"

namespace usv {

class Scenario;

struct VerifyOptions {
  bool figures = true;
  double sign_s_tolerance = 1e-6;  // |s_i| that reads as 0 when sw = sign
  std::string plot_script;         // empty: scripts/plot_claims.py of the source tree
  std::string python = "/usr/bin/python3";
  std::string config_path;         // recorded in the report
  // A claim violated in the run is repeated at this many levels of tighter settings (0: reported
  // as found, unconfirmed), and is numerical when at every level its excess falls to 0 or by
  // confirmation_shrink or more: sqrt(10) per tenfold rtol, an error of order 1/2 in rtol at least.
  int confirmation_levels = 2;
  double confirmation_shrink = 3.1622776601683795;
  // Claims in the claim language, judged on the run besides section 4's and the law's own
  // (formula_claims.hpp): from --claim, --claims FILE, the config's [claims] section or Python.
  std::vector<FormulaClaimSpec> claims;
};

// Which claims a verify checks on a law: section 4's when it is built on the predefined-time
// manifold, and the formula claims (the user's, then the law's own), parsed and checked against the
// run's signal and parameter names. Throws ConfigError for a bad claim, and for a law without the
// manifold and without a claim, saying how to give one.
struct VerifyPlan {
  bool section4 = false;
  std::vector<CheckedFormulaClaim> formulas;
  std::string applies;  // in words, for claims.md and the console
};
VerifyPlan plan_verify(const Scenario& scenario, const VerifyOptions& options);
bool built_on_manifold(const Scenario& scenario);

struct VerifyRunResult {
  VerifyPlan plan;
  RunRecord run;  // status, failure reason, the simulation and the metrics of the run checked
  std::vector<SignalColumn> columns;         // the run's signals (timeseries.csv's columns)
  std::vector<std::vector<double>> values;   // column-major, one value per output sample  // status, failure reason, the simulation and the metrics of the run checked
  LyapunovTrace trace;
  ClaimContext context;
  std::vector<ClaimResult> claims;
  std::string figures_status;  // "written", "disabled", or why not
  bool figures_failed = false;  // asked for and not drawn (verify exits with status 1)
};

// The context of the claims from the scenario and its controller. Throws ConfigError when
// the controller is not built on the predefined-time manifold (controllers/manifold_provider.hpp).
ClaimContext claim_context(const Scenario& scenario, const VerifyOptions& options);

// Runs the scenario (execute_run, writing no run files), evaluates the claims plan_verify gives; with a non-empty out_dir
// (which must exist) writes the claim files there.
VerifyRunResult verify_run(const Scenario& scenario, const std::string& out_dir, const VerifyOptions& options);

// The cross-run claims of the runs below sweep_dir, written to out_dir (claims.json, claims.md).
// sweep_dir is read only when it is finished and no other process writes it
// (open_finished_folder: a ConfigError says why not); out_dir, when another folder, is made ready
// by the caller, and when it is sweep_dir, locked here for the reading and the writing. words:
// how the caller names the folder and --resume in its messages.
ClaimResult verify_sweep(const std::string& sweep_dir, const std::string& out_dir,
                         const StudyFolderWords& words = {"--force", "--resume", "--sweep"});

// The CSV text of a verified run on the manifold (one row per output sample), its columns by name
// and its rows.
std::string verify_timeseries_csv(const LyapunovTrace& trace, const ClaimContext& ctx);
std::vector<std::string> verify_columns(bool adaptive);
std::vector<std::vector<double>> verify_rows(const LyapunovTrace& trace, const ClaimContext& ctx);

}  // namespace usv
