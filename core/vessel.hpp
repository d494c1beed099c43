#pragma once
// A vessel's 3-DOF body-frame dynamics, eq. (1): M nu_dot + C(nu) nu + D(nu) nu = tau + d.
// The description is const; time enters only through modelled parameter variations.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct RigidBodyTerms {
  Mat3 inertia;   // M
  Mat3 coriolis;  // C(nu)
  Mat3 damping;   // D(nu)
};

class VesselModel {
 public:
  virtual ~VesselModel() = default;
  virtual void evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const = 0;

  RigidBodyTerms at(double t, const Vec3& nu) const {
    RigidBodyTerms terms;
    evaluate(t, nu, terms);
    return terms;
  }
};

}  // namespace usv
USVTRACK_API_END
