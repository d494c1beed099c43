#pragma once
// The water's own motion, for the kinetics in the relative velocity nu_r = nu - nu_c (Fossen 2021,
// Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., section 10.3): a horizontal,
// irrotational current of speed V_c(t) flowing towards beta_c(t) in the earth frame. What it is made
// of (a constant, a slowly varying process) is a model's; the loop asks only for its velocity and the
// rate of that velocity at t (core/relative_velocity.hpp).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/diagnostic.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct CurrentSample {
  Vec3 velocity = Vec3::Zero();      // earth frame: [V_c cos beta_c, V_c sin beta_c, 0]
  Vec3 acceleration = Vec3::Zero();  // its time derivative (zero for a constant current)
};

class OceanCurrent {
 public:
  virtual ~OceanCurrent() = default;
  // A smooth function of time alone (the same at every call for the same t), so that the right-hand
  // side stays a function of (t, y) for the integrator.
  virtual CurrentSample at(double t) const = 0;
  // What the current realised, for summary.json's disturbance_diagnostics.
  virtual Diagnostics diagnostics() const { return {}; }
};

}  // namespace usv
USVTRACK_API_END
