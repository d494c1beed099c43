#pragma once
// A vessel's 3-DOF body-frame dynamics, eq. (1): M nu_dot + C(nu) nu + D(nu) nu = tau + d.
// The description is const; time enters only through modelled parameter variations. In a current
// the kinetics take the relative velocity (relative_velocity_terms, Fossen 2021, section 10.3).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct RigidBodyTerms {
  Mat3 inertia;   // M
  Mat3 coriolis;  // C(nu)
  Mat3 damping;   // D(nu)
};

// The kinetics in a current, in the relative velocity nu_r = nu - nu_c (Fossen 2021, section 10.3):
//   M_RB nu_dot + M_A nu_r_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r = tau + d
// split into what moves with the hull (rigid body) and what the water makes of it (added mass,
// hydrodynamic Coriolis and damping). With nu_r = nu the two forces add up to C(nu) nu + D(nu) nu.
struct RelativeVelocityTerms {
  Mat3 rigid_body_inertia;  // M_RB
  Mat3 added_mass;          // M_A
  Vec3 rigid_body_force;    // C_RB(nu) nu
  Vec3 hydrodynamic_force;  // C_A(nu_r) nu_r + D(nu_r) nu_r
};

class VesselModel {
 public:
  virtual ~VesselModel() = default;
  virtual void evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const = 0;
  // The terms of the relative-velocity form at t; false for a model that does not split its
  // terms so (a current is then refused for it, naming the vessel).
  virtual bool relative_velocity_terms(double /*t*/, const Vec3& /*nu*/, const Vec3& /*nu_r*/,
                                       RelativeVelocityTerms& /*out*/) const {
    return false;
  }

  RigidBodyTerms at(double t, const Vec3& nu) const {
    RigidBodyTerms terms;
    evaluate(t, nu, terms);
    return terms;
  }
};

}  // namespace usv
USVTRACK_API_END
