#include "usvtrack/models/supply_vessel.hpp"

#include <cmath>
#include <memory>

#include "usvtrack/core/vessel_registry.hpp"

namespace usv {

SupplyVessel::SupplyVessel(const SupplyVesselData& d) {
  const Mat3 t_inv = Vec3(1.0, 1.0, d.length).asDiagonal();
  inertia_ = d.mass * t_inv * d.inertia_bis * t_inv;
  damping_ = d.mass * std::sqrt(d.gravity / d.length) * t_inv * d.damping_bis * t_inv;
}

void SupplyVessel::evaluate(double, const Vec3&, RigidBodyTerms& out) const {
  out.inertia = inertia_;
  out.coriolis.setZero();
  out.damping = damping_;
}

namespace {

// vessel.model = supply: the plant and the nominal model are the same published model.
VesselFactory supply_vessel_factory() {
  return vessel_factory<SupplyVesselParameters>(
      "supply", "offshore supply vessel, L = 76.2 m (Fossen and Strand 1999): linear low-speed model, Bis-scaled M and D",
      [](const SupplyVesselParameters&) {
        VesselModels models;
        models.plant = std::make_unique<SupplyVessel>();
        models.nominal = std::make_unique<SupplyVessel>();
        return models;
      });
}

}  // namespace

USVTRACK_REGISTER_VESSEL(supply_vessel_factory)

}  // namespace usv
