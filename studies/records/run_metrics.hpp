#pragma once
// What one run gives: how it ended and its numbers. A record shared by every part of studies/ that
// keeps, sends or reports runs (the journal, the MPI messages, the tables), below all of them.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "usvtrack/core/types.hpp"

namespace usv {

// The numbers of one run. Every field is listed, with its unit and meaning, by
// visit_run_metrics (studies/records/result_fields.hpp), which the journal, the MPI messages, runs.csv,
// the statistics and summary.json all read; docs/OUTPUTS.md documents them.
struct RunMetrics {
  double duration = 0.0;       // the simulated time these integrals cover
  Vec3 iae = Vec3::Zero();     // int_0^t_end |eta_e| dt, integrated by CVODE with the state
  Vec3 itae = Vec3::Zero();    // int_0^t_end t |eta_e| dt
  Vec3 control_energy = Vec3::Zero();  // int tau_applied,i^2 dt
  // Settling (core/settling.hpp): the band, the hold time and, per DOF, what the errors did.
  Vec3 tolerance = Vec3::Zero();  // the band of each DOF (m, m, rad)
  double settling_hold = 0.0;
  std::array<std::optional<double>, 3> convergence_time;  // t_s per DOF; empty: censored
  std::array<bool, 3> censored{true, true, true};
  std::array<std::optional<double>, 3> first_entry;
  std::array<int, 3> tolerance_crossings{0, 0, 0};
  std::optional<double> convergence_time_overall;
  bool converged = false;                    // all three DOFs settled
  std::optional<bool> converged_within_T;    // empty: no T, or the run cannot tell
  std::optional<double> predefined_time;     // the controller's T, when it has one
  std::optional<double> steady_state_start;  // where the after-T window starts
  std::array<std::optional<double>, 3> fraction_in_band_after_T;
  std::array<std::optional<double>, 3> sup_abs_error_after_T;
  // Evaluated on the output grid (simulation.output_interval):
  Vec3 peak_tau = Vec3::Zero();             // max |tau_applied,i| over the samples
  Vec3 peak_tau_commanded = Vec3::Zero();   // max |tau_commanded,i| over the samples
  Vec3 tau_total_variation = Vec3::Zero();  // sum |tau_i(t_k+1) - tau_i(t_k)| over the samples
  Vec3 chattering_index = Vec3::Zero();     // total variation per second of simulated time
  // The fraction of tau_applied,i's power above simulation.chattering_cutoff (studies/records/control_effort.hpp).
  std::array<std::optional<double>, 3> tau_high_frequency_fraction;
  std::size_t control_samples = 0;  // the samples a sampled law took (controller.sample_period; 0: continuous)
  std::array<std::optional<double>, 3> saturated_fraction;  // of the samples with |tau_cmd,i| > tau_lim,i
  // What the law's anti-windup did (core/windup_signals.hpp), when the law reports it: the fraction
  // of the samples at which the scheme changed a rate, and the largest change.
  std::optional<double> anti_windup_active_fraction, anti_windup_largest_correction;
  std::optional<double> estimate_freeze_active_fraction, estimate_freeze_largest_correction;
  std::size_t samples = 0;                  // output samples these were taken from
};

// The columns of the metrics that are not finite numbers ("iae_x, itae_x"); empty when all are.
// A run with any is never reported completed.
std::string non_finite_metrics(const RunMetrics& metrics);

// The band as a text: one number when the three are equal ("0.001"), else the three ("0.001, 0.001, 0.005").
std::string band_text(const Vec3& band);

// How a run ended: completed (to t_end), failed (the solver, or an error where it started, stopped
// it; the reason says why), interrupted (stopped by a signal: nothing written), not run (a
// study's run it never started) or not written (the system failed it: its folder or files could
// not be written, a full disk, a folder that went away; never journaled, so --resume runs it again).
enum class RunStatus { not_run, completed, failed, interrupted, not_written };
// "not run", "completed", "failed", "interrupted", "not written": the words of summary.json, runs.csv
// and the journal.
const char* to_string(RunStatus status);
// The status a word names; nullopt for any other text.
std::optional<RunStatus> run_status_named(const std::string& word);

}  // namespace usv
