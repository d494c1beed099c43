#pragma once
// External loads on the vessel, in the body frame. A disturbance may depend on time,
// position and velocity (wave loads depend on heading and speed).
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/diagnostic.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  // The load d(t, eta, nu) of eq. (1), body frame [X, Y, N].
  virtual Vec3 force(double t, const Vec3& eta, const Vec3& nu) const = 0;
  // Optional extra channels written to the time series (for example first-order and drift
  // parts of a wave load); evaluated only at output samples.
  virtual std::vector<std::string> signal_names() const { return {}; }
  virtual void signals(double /*t*/, const Vec3& /*eta*/, const Vec3& /*nu*/, double* /*out*/) const {}
  // What the disturbance says about how it runs on this host and what it realised (summary.json
  // writes the first under "host", the second under "disturbance_diagnostics"); none by default.
  virtual Diagnostics diagnostics() const { return {}; }
};

class NoDisturbance final : public Disturbance {
 public:
  Vec3 force(double, const Vec3&, const Vec3&) const override { return Vec3::Zero(); }
};

}  // namespace usv
USVTRACK_API_END
