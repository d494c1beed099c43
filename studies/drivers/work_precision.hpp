#pragma once
// Work-precision study of one scenario: the error of each integrator setting against a tight
// reference solution, beside what it cost. CVODE BDF and Adams and ARKODE's adaptive explicit
// Runge-Kutta pairs (erk) run at a list of relative tolerances (atol = rtol * atol_ratio),
// fixed-step RK4 at a list of steps. The error is taken
// on the scenario's output grid: max over samples and components of |eta - eta_ref| (m and
// rad alike), and the largest relative error of the three IAE integrals.
#include <string>
#include <vector>

#include "usvtrack/core/types.hpp"
#include "usvtrack/studies/execution/run.hpp"

namespace usv {

struct WorkPrecisionRequest {
  std::string config;                  // scenario INI (may be empty: defaults)
  std::vector<std::string> overrides;  // "key=value", applied to every run
  std::string out_dir;                 // must exist
  unsigned jobs = 0;                   // 0: every core
  std::vector<double> tolerances{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};  // rtol of the adaptive methods
  std::vector<std::string> methods{"bdf", "adams", "erk"};  // the adaptive methods, run at each tolerance
  std::vector<std::string> erk_pairs{"dormand_prince_5"};  // erk: each of these pairs (solver.erk_pair)
  double atol_ratio = 1e-2;            // atol = rtol * atol_ratio
  std::vector<double> rk4_steps{1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4};  // s
  double reference_rtol = 1e-12;       // the reference: CVODE BDF at these, integrals error-controlled
  double reference_atol = 1e-14;
  bool figures = true;
  std::string plot_script;             // scripts/plot_work_precision.py
};

struct WorkPrecisionPoint {
  std::string method;  // "reference", "bdf", "adams", "erk", "rk4"
  double rtol = 0.0, atol = 0.0, step = 0.0;  // the setting (0 where it does not apply)
  std::string erk_pair;  // erk only
  RunStatus status = RunStatus::not_run;
  std::string reason;  // why it failed
  double max_eta_error = 0.0;       // max_k max_i |eta_i(t_k) - eta_ref,i(t_k)|
  double iae_relative_error = 0.0;  // max_i |IAE_i - IAE_ref,i| / |IAE_ref,i|
  Vec3 iae = Vec3::Zero();
  long steps = 0;
  long rhs_evals = 0;
  long quadrature_rhs_evals = 0;  // CVODE's evaluations of the integrals alone (part of rhs_evals)
  double wall_s = 0.0;
  double cpu_s = 0.0;  // the CPU time of the thread that ran it: the cost to compare under --jobs 2
};

struct WorkPrecisionOutcome {
  WorkPrecisionPoint reference;
  std::vector<WorkPrecisionPoint> points;  // bdf (by tolerance), adams, erk (by pair, then tolerance), rk4 (by step)
  std::size_t samples = 0;                 // output samples the errors are taken over
  bool figures_drawn = false;
  std::string figures_note;  // why no figure (empty when drawn)
};

// Throws ConfigError for a tolerance outside (0, 1), a step or atol ratio that is not positive,
// an unknown method or erk pair, or no setting at all.
void check_work_precision_request(const WorkPrecisionRequest& request);

// Runs every setting (on request.jobs threads), writes out_dir/work_precision.csv and, when
// asked and python3 with matplotlib is there, out_dir/figures/work_precision.{png,svg}.
// Throws ConfigError for bad values (before anything runs) and when the reference fails.
WorkPrecisionOutcome run_work_precision(const WorkPrecisionRequest& request);

// The CSV: the reference first, then one row per point.
std::string work_precision_csv(const WorkPrecisionOutcome& outcome);

}  // namespace usv
