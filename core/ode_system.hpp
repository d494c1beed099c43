#pragma once
// The interface an integrator sees: y' = f(t, y) with witness functions and time events.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/events.hpp"

USVTRACK_API_BEGIN
namespace usv {

// Return codes of rhs(), in the integrator's convention.
inline constexpr int rhs_ok = 0;
inline constexpr int rhs_recoverable = 1;     // try a smaller step
inline constexpr int rhs_unrecoverable = -1;  // stop the run

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  // The last quadrature_size() components of y are integrals (costs, metrics): no derivative
  // depends on them. An integrator may integrate them apart from the differential states, outside
  // its Newton iteration and, if asked, outside its error control.
  virtual std::size_t quadrature_size() const { return 0; }
  virtual int rhs(double t, const double* y, double* ydot) const = 0;
  // The derivatives of the integrals alone (quadrature_size() entries). The default takes them
  // from a full rhs(); a system overrides it when its integrands are cheaper than the rest.
  virtual int quadrature_rhs(double t, const double* y, double* qdot) const {
    std::vector<double> ydot(size());
    const int flag = rhs(t, y, ydot.data());
    std::copy(ydot.end() - static_cast<long>(quadrature_size()), ydot.end(), qdot);
    return flag;
  }
  // The discrete_size() entries just before the integrals are held: no derivative of theirs is
  // integrated (rhs() writes 0 for them), and only apply_event() changes them, at a time event. A
  // sampled-data controller keeps what it holds between its samples there.
  virtual std::size_t discrete_size() const { return 0; }
  // Called at every time event and periodic event, with the whole state where the integrator
  // stands; may change the discrete entries of y (only those), and returns true when it did, so
  // that the integrator restarts from the changed state.
  virtual bool apply_event(const EventRecord& /*event*/, double* /*y*/) const { return false; }
  virtual std::vector<PeriodicTimeEvent> periodic_events() const { return {}; }
  virtual const std::vector<WitnessSpec>& witnesses() const {
    static const std::vector<WitnessSpec> none;
    return none;
  }
  virtual void witness_values(double /*t*/, const double* /*y*/, double* /*g*/) const {}
  virtual std::vector<TimeEvent> time_events() const { return {}; }
};

}  // namespace usv
USVTRACK_API_END
