#pragma once
// The interface an integrator sees: y' = f(t, y) with witness functions and time events.
#include <cstddef>
#include <vector>

#include "core/events.hpp"

namespace usv {

// Return codes of rhs(), in the integrator's convention.
inline constexpr int rhs_ok = 0;
inline constexpr int rhs_recoverable = 1;     // try a smaller step
inline constexpr int rhs_unrecoverable = -1;  // stop the run

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual int rhs(double t, const double* y, double* ydot) const = 0;
  virtual const std::vector<WitnessSpec>& witnesses() const {
    static const std::vector<WitnessSpec> none;
    return none;
  }
  virtual void witness_values(double /*t*/, const double* /*y*/, double* /*g*/) const {}
  virtual std::vector<TimeEvent> time_events() const { return {}; }
};

}  // namespace usv
