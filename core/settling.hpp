#pragma once
// Settling of the tracking errors, from the witness crossings |eta_e,i| = tol_i located by the
// integrator's rootfinding (never from output samples), and what the errors do after the
// predefined time T.
//
// A DOF has settled at t_s when |eta_e,i| stays inside its band from t_s to the end of the run
// AND the run goes on for at least the hold time after t_s. Otherwise it is right-censored: not
// settled by t_end (no time is reported), so that a last entry into the band just before the run
// ends is never mistaken for convergence. docs/OUTPUTS.md, "Settling", states the rule.
#include <array>
#include <optional>
#include <string>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/events.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct SettlingOptions {
  double t0 = 0.0;
  double hold = 0.0;                       // s: how long the run must go on after t_s
  std::optional<double> window_start;      // the start of the after-T window (usually T itself)
  std::optional<double> predefined_time;   // T, for "settled within T"
};

struct DofSettling {
  std::optional<double> settling_time;  // t_s; empty when censored
  bool censored = true;                 // not settled by the end of the run
  std::optional<double> last_entry;     // the last entry into the band (t0 if inside throughout); empty if outside at the end
  std::optional<double> first_entry;    // the first time inside the band; empty if never
  int crossings = 0;                    // located crossings of the band's edge, either way
  std::optional<double> fraction_in_band_after;  // of [window_start, t_end]; empty without a window
  std::optional<double> sup_abs_error_after;     // largest |eta_e,i| over the output samples from window_start on
};

struct SettlingReport {
  std::array<DofSettling, 3> dof;
  std::optional<double> overall;  // the latest t_s of the three, when all three settled
  bool overall_censored = true;
  // Settled by T: true, false, or empty when the run cannot tell (no T, or every DOF was inside
  // its band from T on but the run ended before the hold time had passed).
  std::optional<bool> within_predefined_time;
};

class SettlingTracker {
 public:
  // witnesses[i] names the witness function of DOF i; initially_inside[i] says whether
  // |eta_e,i(t0)| < tol_i.
  SettlingTracker(std::array<std::string, 3> witnesses, std::array<bool, 3> initially_inside,
                  const SettlingOptions& options);

  void on_event(const EventRecord& event);
  // An output sample: the tracking errors eta - eta_d at t.
  void on_sample(double t, const Vec3& eta_e);
  SettlingReport finish(double t_end) const;

 private:
  struct Dof {
    bool inside = false;
    double last_change = 0.0;  // time of the last crossing (t0 before the first)
    std::optional<double> first_entry;
    int crossings = 0;
    double inside_after = 0.0;  // time inside the band within the window, up to last_change
    double sup_after = 0.0;
    bool sampled_after = false;
  };
  double inside_part_after(double from, double to) const;  // overlap of [from, to] with the window

  std::array<std::string, 3> witnesses_;
  SettlingOptions options_;
  std::array<Dof, 3> dof_;
};

}  // namespace usv
USVTRACK_API_END
