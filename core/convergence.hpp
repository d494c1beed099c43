#pragma once
// Convergence time from witness crossings: the time after which |eta_e,i| stays below its
// tolerance, found from every located crossing (never from output samples).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/events.hpp"

namespace usv {

class ConvergenceTracker {
 public:
  // names[i] is the witness of DOF i; initially_below[i] says whether |eta_e,i(t0)| < tol_i.
  ConvergenceTracker(std::array<std::string, 3> names, std::array<bool, 3> initially_below, double t0);

  void on_event(const EventRecord& event);
  // Time of the last entry into the band per DOF, or nullopt if outside it at the end.
  std::array<std::optional<double>, 3> convergence_times() const;
  // The latest of the three, or nullopt if any DOF did not converge.
  std::optional<double> overall() const;
  std::array<int, 3> crossings() const { return crossings_; }

 private:
  std::array<std::string, 3> names_;
  std::array<bool, 3> below_;
  std::array<double, 3> entered_;
  std::array<int, 3> crossings_{0, 0, 0};
};

}  // namespace usv
