#include "usvtrack/core/settling.hpp"

#include <algorithm>
#include <cmath>

namespace usv {

SettlingTracker::SettlingTracker(std::array<std::string, 3> witnesses, std::array<bool, 3> initially_inside,
                                 const SettlingOptions& options)
    : witnesses_(std::move(witnesses)), options_(options) {
  for (int i = 0; i < 3; ++i) {
    dof_[i].inside = initially_inside[i];
    dof_[i].last_change = options.t0;
    if (initially_inside[i]) dof_[i].first_entry = options.t0;
  }
}

double SettlingTracker::inside_part_after(double from, double to) const {
  if (!options_.window_start) return 0.0;
  return std::max(0.0, to - std::max(from, *options_.window_start));
}

void SettlingTracker::on_event(const EventRecord& event) {
  for (int i = 0; i < 3; ++i) {
    if (event.name != witnesses_[i]) continue;
    Dof& d = dof_[i];
    ++d.crossings;
    // The witness is |e| - tol: falling means entering the band, rising means leaving it.
    const bool inside = event.direction < 0 ? true : event.direction > 0 ? false : d.inside;
    if (d.inside) d.inside_after += inside_part_after(d.last_change, event.time);
    if (inside && !d.first_entry) d.first_entry = event.time;
    d.inside = inside;
    d.last_change = event.time;
  }
}

void SettlingTracker::on_sample(double t, const Vec3& eta_e) {
  if (!options_.window_start || t < *options_.window_start) return;
  for (int i = 0; i < 3; ++i) {
    dof_[i].sup_after = std::max(dof_[i].sup_after, std::abs(eta_e[i]));
    dof_[i].sampled_after = true;
  }
}

SettlingReport SettlingTracker::finish(double t_end) const {
  SettlingReport r;
  const auto& T = options_.predefined_time;
  bool all_settled = true, outside_after_T = false;
  double latest = options_.t0;
  for (int i = 0; i < 3; ++i) {
    const Dof& d = dof_[i];
    DofSettling& out = r.dof[i];
    out.crossings = d.crossings;
    out.first_entry = d.first_entry;
    if (d.inside) out.last_entry = d.last_change;
    out.censored = !(d.inside && t_end - d.last_change >= options_.hold);
    if (!out.censored) {
      out.settling_time = d.last_change;
      latest = std::max(latest, d.last_change);
    }
    all_settled = all_settled && !out.censored;
    if (options_.window_start && t_end > *options_.window_start) {
      const double inside = d.inside_after + (d.inside ? inside_part_after(d.last_change, t_end) : 0.0);
      out.fraction_in_band_after = inside / (t_end - *options_.window_start);
    }
    if (d.sampled_after) out.sup_abs_error_after = d.sup_after;
    // Outside the band at some time after T: it is outside at the end of a run that passed T,
    // or its last entry came after T.
    if (T && ((!d.inside && t_end > *T) || (d.inside && d.last_change > *T))) outside_after_T = true;
  }
  r.overall_censored = !all_settled;
  if (all_settled) r.overall = latest;
  if (T) {
    if (r.overall) r.within_predefined_time = *r.overall <= *T;
    else if (outside_after_T) r.within_predefined_time = false;
  }
  return r;
}

}  // namespace usv
