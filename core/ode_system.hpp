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
  virtual const std::vector<WitnessSpec>& witnesses() const {
    static const std::vector<WitnessSpec> none;
    return none;
  }
  virtual void witness_values(double /*t*/, const double* /*y*/, double* /*g*/) const {}
  virtual std::vector<TimeEvent> time_events() const { return {}; }
};

}  // namespace usv
USVTRACK_API_END
