#pragma once
// An offshore supply vessel (L = 76.2 m, m = 6000 t), the second fully actuated vessel: the
// low-speed model M nu_dot + D nu = tau of Fossen and Strand (1999), "Passive nonlinear observer
// design for ships using Lyapunov methods: full-scale experiments with a supply vessel",
// Automatica 35(1), 3-16, with M and D given nondimensionally in the Bis system (Fossen 2021,
// Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., app. D):
//   M = m T^-1 M'' T^-1,  D = m sqrt(g / L) T^-1 D'' T^-1,  T^-1 = diag(1, 1, L).
// The numbers are those of Fossen's Python Vehicle Simulator (vehicles/supply.py, after Fossen,
// Sagatun and Sorensen (1996), "Identification of dynamically positioned ships", Control
// Engineering Practice 4(3), 369-376; MSS supply.m holds the same vessel). The model is linear and has no Coriolis terms (C = 0), as the source's: it is a
// station-keeping and low-speed model, valid for the slow trajectories of configs/supply-vessel.ini.
// Its thrusters are the layout configs/supply-thrusters.csv (two bow and two stern tunnel
// thrusters, two main propellers).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct SupplyVesselData {
  double mass = 6000.0e3;  // m (kg)
  double length = 76.2;    // L (m)
  double gravity = 9.81;   // g (m/s^2)
  // M'' and D'' (Bis system), row by row (vehicles/supply.py).
  Mat3 inertia_bis = (Mat3() << 1.1274, 0.0, 0.0, 0.0, 1.8902, -0.0744, 0.0, -0.0744, 0.1278).finished();
  Mat3 damping_bis = (Mat3() << 0.0358, 0.0, 0.0, 0.0, 0.1183, -0.0124, 0.0, -0.0041, 0.0308).finished();
};

// The [vessel] keys of vessel.model = supply: none (its model has no parameter variation; the keys
// of eq. 56, vessel.uncertainty and vessel.uncertainty_scale, belong to Cybership II and are refused
// with this vessel).
struct SupplyVesselParameters {
  template <class Archive>
  void serialize(Archive&) {}
};

class SupplyVessel final : public VesselModel {
 public:
  explicit SupplyVessel(const SupplyVesselData& data = {});

  void evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const override;

  const Mat3& inertia() const { return inertia_; }  // M (kg, kg m, kg m^2)
  const Mat3& damping() const { return damping_; }  // D (kg/s, kg m/s, kg m^2/s)

 private:
  Mat3 inertia_, damping_;
};

}  // namespace usv
USVTRACK_API_END
