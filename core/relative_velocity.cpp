#include "usvtrack/core/relative_velocity.hpp"

#include <cmath>
#include <limits>

namespace usv {

BodyCurrent body_current(const CurrentSample& current, double psi, double r) {
  const double c = std::cos(psi), s = std::sin(psi);
  const auto to_body = [c, s](const Vec3& v) { return Vec3{c * v[0] + s * v[1], -s * v[0] + c * v[1], 0.0}; };
  BodyCurrent b;
  b.velocity = to_body(current.velocity);
  // d/dt R^T = -S(r) R^T, and -S(r) [u_c, v_c, 0] = [r v_c, -r u_c, 0]
  b.acceleration = to_body(current.acceleration) + Vec3{r * b.velocity[1], -r * b.velocity[0], 0.0};
  return b;
}

Vec3 kinetics_in_current(const VesselModel& plant, double t, const Vec3& eta, const Vec3& nu, const Vec3& force,
                         const CurrentSample& current) {
  const BodyCurrent c = body_current(current, eta[2], nu[2]);
  RelativeVelocityTerms terms;
  if (!plant.relative_velocity_terms(t, nu, nu - c.velocity, terms))
    return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  const Vec3 rhs = force - terms.rigid_body_force - terms.hydrodynamic_force + terms.added_mass * c.acceleration;
  return (terms.rigid_body_inertia + terms.added_mass).partialPivLu().solve(rhs);
}

Vec3 current_load(const VesselModel& plant, double t, const Vec3& eta, const Vec3& nu, const CurrentSample& current) {
  const BodyCurrent c = body_current(current, eta[2], nu[2]);
  RelativeVelocityTerms terms;
  if (!plant.relative_velocity_terms(t, nu, nu - c.velocity, terms))
    return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  RigidBodyTerms still;
  plant.evaluate(t, nu, still);
  return still.coriolis * nu + still.damping * nu - terms.rigid_body_force - terms.hydrodynamic_force +
         terms.added_mass * c.acceleration;
}

std::vector<std::string> CurrentSignals::signal_names() const {
  return {"ocean_current_u", "ocean_current_v", "ocean_current_x", "ocean_current_y", "ocean_current_n"};
}

void CurrentSignals::signals(double t, const Vec3& eta, const Vec3& nu, double* out) const {
  const CurrentSample sample = current_.at(t);
  const BodyCurrent c = body_current(sample, eta[2], nu[2]);
  const Vec3 load = current_load(plant_, t, eta, nu, sample);
  out[0] = c.velocity[0];
  out[1] = c.velocity[1];
  for (int i = 0; i < 3; ++i) out[2 + i] = load[i];
}

}  // namespace usv
