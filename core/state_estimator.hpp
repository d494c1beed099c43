#pragma once
// A state estimator that the law reads instead of the true state: from what the sensors measure
// (eta and nu with their noise, core/closed_loop.hpp's MeasurementNoise) and the applied tau it
// integrates states of its own, which live in the closed loop's state (the block estimator_state),
// and gives the estimates of eta and nu the law is handed. Built once, const afterwards.
#include <cstddef>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

class StateEstimator {
 public:
  virtual ~StateEstimator() = default;
  virtual std::size_t state_size() const = 0;
  virtual std::vector<std::string> state_names() const = 0;
  // Its states at t0 from the first measurement.
  virtual void initial_state(const Vec3& eta_measured, const Vec3& nu_measured, double* x) const = 0;
  // dx/dt at t from the measurement and the applied tau. Called from the right-hand side: must not allocate.
  virtual void derivative(double t, const Vec3& eta_measured, const Vec3& nu_measured, const Vec3& tau_applied,
                          const double* x, double* x_dot) const = 0;
  // The estimates the law reads.
  virtual void estimate(const double* x, Vec3& eta, Vec3& nu) const = 0;
  virtual ParameterReport parameters() const = 0;
};

}  // namespace usv
USVTRACK_API_END
