#pragma once
// The one list of the fields of a run's result: name, unit and meaning of every number of
// RunMetrics and StudyRunResult, in order. The journal, the MPI messages, runs.csv, metrics.csv,
// the Monte Carlo statistics and summary.json's "metrics" all walk this list, so a new field is
// added here once and reaches every one of them (docs/OUTPUTS.md lists the fields; a test checks
// that it lists them all).
//
// visit_run_metrics(metrics, visit) calls visit(field, value) for each field, where value is a
// reference to one of: double, bool, int, long, std::size_t, std::string, RunStatus, std::optional<double>,
// std::optional<bool>, Vec3, or std::array<T, 3> of double, bool, int or std::optional<double>.
// for_each_column() expands a 3-component value into its columns (iae_x, iae_y, iae_psi).
#include <array>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "usvtrack/studies/records/study_run.hpp"

namespace usv {

// The components of a field: none (a scalar), the DOFs x, y, psi (earth frame) or the axes
// X, Y, N (body frame).
enum class FieldAxes { none, dof, body };

// The values a field can take, which chooses the interval its statistics give (a mean's interval
// must stay inside them: studies/reports/statistics.hpp): any real (Student's t), a non-negative
// quantity or a fraction in [0, 1] (the bootstrap). A 1/0 flag is a proportion whatever its range.
enum class FieldRange { real, non_negative, unit_interval };
const char* to_string(FieldRange range);  // "real", ">= 0", "[0, 1]"

struct FieldInfo {
  const char* name;         // summary.json key; the column is name or name_<component>
  FieldAxes axes = FieldAxes::none;
  const char* unit = "";    // one unit, or one per component separated by '|' ("m s|m s|rad s")
  const char* description = "";
  FieldRange range = FieldRange::real;
  bool tabulated = true;    // in runs.csv, metrics.csv and the statistics (wall_s is not: timings.csv)
};

// One column of a field (its texts are string literals, so a Column may be kept).
struct Column {
  FieldInfo field;
  int component = -1;  // -1: a scalar field
  std::string name() const;
  std::string unit() const;
};

const char* component_name(FieldAxes axes, int component);  // "x", "y", "psi" or "X", "Y", "N"

template <class T>
struct is_three : std::false_type {};
template <class T>
struct is_three<std::array<T, 3>> : std::true_type {};

// Calls f(column, scalar) for the value itself, or for each of its three components.
template <class T, class F>
void for_each_column(const FieldInfo& field, T& value, F&& f) {
  using Plain = std::remove_const_t<T>;
  if constexpr (std::is_same_v<Plain, Vec3> || is_three<Plain>::value) {
    for (int k = 0; k < 3; ++k) f(Column{field, k}, value[k]);
  } else {
    f(Column{field, -1}, value);
  }
}

template <class Metrics, class Visit>
void visit_run_metrics(Metrics& m, Visit&& visit) {
  using A = FieldAxes;
  using R = FieldRange;
  visit(FieldInfo{"duration", A::none, "s", "simulated time the integrals cover (t_end - t0)", R::non_negative}, m.duration);
  visit(FieldInfo{"iae", A::dof, "m s|m s|rad s", "IAE, the integral of |eta_e,i| over the run (Table 2, 4)", R::non_negative}, m.iae);
  visit(FieldInfo{"itae", A::dof, "m s^2|m s^2|rad s^2", "ITAE, the integral of t |eta_e,i| over the run (Table 3, 5)", R::non_negative},
        m.itae);
  visit(FieldInfo{"control_energy", A::body, "N^2 s|N^2 s|N^2 m^2 s", "the integral of tau_applied,i^2", R::non_negative},
        m.control_energy);
  visit(FieldInfo{"convergence_tolerance", A::dof, "m|m|rad",
                  "the band of each DOF: |eta_e,i| below it counts as converged (simulation.convergence_tolerance, "
                  "or the relative band where it is wider)", R::non_negative},
        m.tolerance);
  visit(FieldInfo{"settling_hold", A::none, "s", "how long the run must go on after t_s for a DOF to count as settled", R::non_negative},
        m.settling_hold);
  visit(FieldInfo{"convergence_time", A::dof, "s",
                  "t_s: the last entry into the band, when the error stays inside to the end and the run goes on for "
                  "at least settling_hold after it; empty when censored", R::non_negative},
        m.convergence_time);
  visit(FieldInfo{"censored", A::dof, "",
                  "1 when the DOF did not settle by t_end (outside the band at the end, or inside for less than "
                  "settling_hold), 0 when it settled", R::unit_interval},
        m.censored);
  visit(FieldInfo{"first_entry_time", A::dof, "s", "the first time inside the band; empty if never", R::non_negative}, m.first_entry);
  visit(FieldInfo{"tolerance_crossings", A::dof, "", "crossings of the band's edge, either way, located by rootfinding", R::non_negative},
        m.tolerance_crossings);
  visit(FieldInfo{"convergence_time_overall", A::none, "s", "the latest t_s of the three DOFs; empty unless all settled", R::non_negative},
        m.convergence_time_overall);
  visit(FieldInfo{"converged", A::none, "", "1 when all three DOFs settled", R::unit_interval}, m.converged);
  visit(FieldInfo{"converged_within_T", A::none, "",
                  "1 when all three settled by T, 0 when some DOF was outside its band after T, empty when the run "
                  "cannot tell (no T, or inside from T on but for less than settling_hold)", R::unit_interval},
        m.converged_within_T);
  visit(FieldInfo{"predefined_time", A::none, "s", "the controller's predefined time T; empty without one", R::non_negative},
        m.predefined_time);
  visit(FieldInfo{"steady_state_start", A::none, "s",
                  "the start of the after-T window (simulation.steady_state_start, else T); empty without one", R::non_negative},
        m.steady_state_start);
  visit(FieldInfo{"fraction_in_band_after_T", A::dof, "",
                  "the fraction of the after-T window spent inside the band (from the located crossings)", R::unit_interval},
        m.fraction_in_band_after_T);
  visit(FieldInfo{"sup_abs_error_after_T", A::dof, "m|m|rad",
                  "the largest |eta_e,i| over the output samples of the after-T window", R::non_negative},
        m.sup_abs_error_after_T);
  visit(FieldInfo{"peak_tau", A::body, "N|N|N m", "the largest |tau_applied,i| over the output samples", R::non_negative}, m.peak_tau);
  visit(FieldInfo{"peak_tau_commanded", A::body, "N|N|N m", "the largest |tau_commanded,i| over the output samples", R::non_negative},
        m.peak_tau_commanded);
  visit(FieldInfo{"tau_total_variation", A::body, "N|N|N m",
                  "the sum of |tau_applied,i(t_k+1) - tau_applied,i(t_k)| over the output samples", R::non_negative},
        m.tau_total_variation);
  visit(FieldInfo{"chattering_index", A::body, "N/s|N/s|N m/s", "tau_total_variation per second of simulated time", R::non_negative},
        m.chattering_index);
  visit(FieldInfo{"tau_high_frequency_fraction", A::body, "",
                  "the fraction of tau_applied,i's power (about its mean) above simulation.chattering_cutoff, from the "
                  "averaged periodogram of the output samples (segments of 4096); empty when tau_i does not vary or "
                  "the cutoff is at or above the output grid's Nyquist frequency", R::unit_interval},
        m.tau_high_frequency_fraction);
  visit(FieldInfo{"control_samples", A::none, "",
                  "the samples a sampled law took, at t0 + k controller.sample_period (0: a continuous law)",
                  R::non_negative},
        m.control_samples);
  visit(FieldInfo{"saturated_fraction", A::body, "",
                  "the fraction of the output samples with |tau_commanded,i| above the actuator's limit; empty "
                  "without a limit", R::unit_interval},
        m.saturated_fraction);
  visit(FieldInfo{"anti_windup_active_fraction", A::none, "",
                  "the fraction of the output samples at which the law's anti-windup changed the rate of its integral "
                  "state; empty when the law reports no such scheme (core/windup_signals.hpp)", R::unit_interval},
        m.anti_windup_active_fraction);
  visit(FieldInfo{"anti_windup_largest_correction", A::none, "",
                  "the largest change the anti-windup made to one component of the integral's rate over the output "
                  "samples, in the integral's unit per second", R::non_negative},
        m.anti_windup_largest_correction);
  visit(FieldInfo{"estimate_freeze_active_fraction", A::none, "",
                  "the fraction of the output samples at which the freeze of the adaptive estimate under saturation "
                  "slowed its growth; empty when not in use", R::unit_interval},
        m.estimate_freeze_active_fraction);
  visit(FieldInfo{"estimate_freeze_largest_correction", A::none, "",
                  "the largest change the freeze made to the estimate's rate over the output samples, in the "
                  "estimate's unit per second", R::non_negative},
        m.estimate_freeze_largest_correction);
  visit(FieldInfo{"input_statistics_samples", A::none, "", "the output samples the peak, variation and saturated "
                                                           "fraction were taken from", R::non_negative},
        m.samples);
}

// What ran and how it ended.
template <class Result, class Visit>
void visit_run_identity(Result& r, Visit&& visit) {
  using A = FieldAxes;
  visit(FieldInfo{"controller", A::none, "", "the controller's registered name"}, r.controller);
  visit(FieldInfo{"status", A::none, "", "completed or failed"}, r.status);  // RunStatus, as its word
  visit(FieldInfo{"reason", A::none, "",
                  "why the run failed (the solver's flag and message; in a CSV table quoted when it holds a ',' or "
                  "a '\"'); empty when completed"},
        r.reason);
}

// What the run cost.
template <class Result, class Visit>
void visit_run_cost(Result& r, Visit&& visit) {
  using A = FieldAxes;
  using R = FieldRange;
  visit(FieldInfo{"t_final", A::none, "s", "where the run ended (t_end, or where the solver stopped)", R::non_negative}, r.t_final);
  visit(FieldInfo{"steps", A::none, "", "integrator steps", R::non_negative}, r.steps);
  visit(FieldInfo{"rhs_evals", A::none, "", "right-hand side evaluations", R::non_negative}, r.rhs_evals);
  visit(FieldInfo{"wall_s", A::none, "s", "wall-clock time of the run (timings.csv)", R::non_negative, false}, r.wall_s);
}

// Every field of a StudyRunResult: identity, metrics, cost.
template <class Result, class Visit>
void visit_study_run_result(Result& r, Visit&& visit) {
  visit_run_identity(r, visit);
  visit_run_metrics(r.metrics, visit);
  visit_run_cost(r, visit);
}

// Tripwires: a field added to either struct changes its size; it must then be visited above.
namespace result_fields_detail {
struct RunMetricsMirror {
  double duration;
  Vec3 iae, itae, control_energy;
  Vec3 tolerance;
  double settling_hold;
  std::array<std::optional<double>, 3> convergence_time;
  std::array<bool, 3> censored;
  std::array<std::optional<double>, 3> first_entry;
  std::array<int, 3> tolerance_crossings;
  std::optional<double> convergence_time_overall;
  bool converged;
  std::optional<bool> converged_within_T;
  std::optional<double> predefined_time, steady_state_start;
  std::array<std::optional<double>, 3> fraction_in_band_after_T, sup_abs_error_after_T;
  Vec3 peak_tau, peak_tau_commanded, tau_total_variation, chattering_index;
  std::array<std::optional<double>, 3> tau_high_frequency_fraction;
  std::size_t control_samples;
  std::array<std::optional<double>, 3> saturated_fraction;
  std::optional<double> anti_windup_active_fraction, anti_windup_largest_correction;
  std::optional<double> estimate_freeze_active_fraction, estimate_freeze_largest_correction;
  std::size_t samples;
};
struct StudyRunResultMirror {
  RunStatus status;
  std::string reason, controller;
  RunMetrics metrics;
  double t_final;
  long steps, rhs_evals;
  double wall_s;
};
static_assert(sizeof(RunMetricsMirror) == sizeof(RunMetrics), "RunMetrics changed: visit the new field above");
static_assert(sizeof(StudyRunResultMirror) == sizeof(StudyRunResult), "StudyRunResult changed: visit the new field above");
}  // namespace result_fields_detail

// A scalar of a result as text, the same in the journal and the CSV tables: numbers in their
// shortest exact form, an empty optional as "", a bool as 1 or 0.
std::string scalar_text(double v);
std::string scalar_text(const std::optional<double>& v);
std::string scalar_text(bool v);
std::string scalar_text(const std::optional<bool>& v);
std::string scalar_text(int v);
std::string scalar_text(long v);
std::string scalar_text(std::size_t v);
std::string scalar_text(const std::string& v);
std::string scalar_text(RunStatus v);
// The inverse: false when the text is no value of that type.
bool read_scalar_text(const std::string& text, double& v);
bool read_scalar_text(const std::string& text, std::optional<double>& v);
bool read_scalar_text(const std::string& text, bool& v);
bool read_scalar_text(const std::string& text, std::optional<bool>& v);
bool read_scalar_text(const std::string& text, int& v);
bool read_scalar_text(const std::string& text, long& v);
bool read_scalar_text(const std::string& text, std::size_t& v);
bool read_scalar_text(const std::string& text, std::string& v);
bool read_scalar_text(const std::string& text, RunStatus& v);

// The Markdown table of every field (`usvtrack fields`, docs/OUTPUTS.md): its columns in runs.csv
// and metrics.csv, its unit, where summary.json holds it and what it is.
std::string result_fields_markdown();

// Every tabulated column of a study's result, in order (runs.csv and metrics.csv after their own
// leading columns).
std::vector<Column> result_columns();

}  // namespace usv
