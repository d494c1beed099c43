#pragma once
// The kinetics of a vessel in a current (Fossen 2021, section 10.3). With the current's body-frame
// velocity nu_c = R(psi)^T v_c and its rate nu_c_dot = R(psi)^T v_c_dot - S(r) nu_c, the equation
//   M_RB nu_dot + M_A nu_r_dot + C_RB(nu) nu + C_A(nu_r) nu_r + D(nu_r) nu_r = tau + d,  nu_r = nu - nu_c
// is solved for nu_dot:
//   (M_RB + M_A) nu_dot = tau + d - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r + M_A nu_c_dot.
// For a constant irrotational current this is M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = tau + d
// (Fossen's Property 10.1; tests/core/relative_velocity_test.cpp checks it on Cybership II).
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/ocean_current.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct BodyCurrent {
  Vec3 velocity;      // nu_c = R(psi)^T v_c = [u_c, v_c, 0]
  Vec3 acceleration;  // d nu_c / dt = R(psi)^T v_c_dot - S(r) nu_c
};

BodyCurrent body_current(const CurrentSample& current, double psi, double r);

// nu_dot of the relative-velocity form under the force tau + d; NaN when the model has no such form.
Vec3 kinetics_in_current(const VesselModel& plant, double t, const Vec3& eta, const Vec3& nu, const Vec3& force,
                         const CurrentSample& current);

// The load the current exerts, compared with still water: the d that would give the still-water form
// M nu_dot + C(nu) nu + D(nu) nu = tau + d the same nu_dot,
//   C(nu) nu + D(nu) nu - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r + M_A nu_c_dot.
Vec3 current_load(const VesselModel& plant, double t, const Vec3& eta, const Vec3& nu, const CurrentSample& current);

// The current in the time series, as the columns of a disturbance (dist_ocean_current_u, _v: nu_c; dist_ocean_current_x,
// _y, _n: current_load). Its force is zero: the current acts through the relative velocity of the
// kinetics (ClosedLoopParts::current), not as a load added to d.
class CurrentSignals final : public Disturbance {
 public:
  CurrentSignals(const VesselModel& plant, const OceanCurrent& current) : plant_(plant), current_(current) {}
  Vec3 force(double, const Vec3&, const Vec3&) const override { return Vec3::Zero(); }
  std::vector<std::string> signal_names() const override;
  void signals(double t, const Vec3& eta, const Vec3& nu, double* out) const override;
  Diagnostics diagnostics() const override { return current_.diagnostics(); }

 private:
  const VesselModel& plant_;
  const OceanCurrent& current_;
};

}  // namespace usv
USVTRACK_API_END
