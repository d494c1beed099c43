#include "core/convergence.hpp"

#include <algorithm>

namespace usv {

ConvergenceTracker::ConvergenceTracker(std::array<std::string, 3> names, std::array<bool, 3> initially_below,
                                       double t0)
    : names_(std::move(names)), below_(initially_below), entered_{t0, t0, t0} {}

void ConvergenceTracker::on_event(const EventRecord& event) {
  for (int i = 0; i < 3; ++i) {
    if (event.name != names_[i]) continue;
    ++crossings_[i];
    // The witness is |e| - tol: falling means entering the band, rising means leaving it.
    if (event.direction < 0) {
      below_[i] = true;
      entered_[i] = event.time;
    } else if (event.direction > 0) {
      below_[i] = false;
    }
  }
}

std::array<std::optional<double>, 3> ConvergenceTracker::convergence_times() const {
  std::array<std::optional<double>, 3> out;
  for (int i = 0; i < 3; ++i)
    if (below_[i]) out[i] = entered_[i];
  return out;
}

std::optional<double> ConvergenceTracker::overall() const {
  double latest = 0.0;
  for (const auto& t : convergence_times()) {
    if (!t) return std::nullopt;
    latest = std::max(latest, *t);
  }
  return latest;
}

}  // namespace usv
