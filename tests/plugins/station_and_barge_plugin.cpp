// A plugin of the two kinds that share a config section: a reference "station" (hold a point and
// a heading; keys reference.station_x, ...) and a vessel model "test-barge" (a symmetric hull with
// diagonal inertia and linear damping; keys vessel.mass, ...), the same model as plant and as
// nominal.
#include <memory>

#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/vessel_registry.hpp"

namespace {

class Station final : public usv::Reference {
 public:
  explicit Station(const usv::Vec3& pose) : pose_(pose) {}
  usv::ReferenceSample at(double) const override { return {pose_, usv::Vec3::Zero(), usv::Vec3::Zero()}; }

 private:
  usv::Vec3 pose_;
};

struct StationParameters {
  double x = 1.0, y = 2.0, heading = 0.5;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("station_x", x, "1", "station: x", "m");
    a.real("station_y", y, "2", "station: y", "m");
    a.real("station_heading", heading, "0.5", "station: heading", "rad");
  }
};

usv::ReferenceFactory station_factory() {
  return usv::reference_factory<StationParameters>("station", "hold a point and a heading", [](const StationParameters& p) {
    return std::make_unique<Station>(usv::Vec3(p.x, p.y, p.heading));
  });
}

// M = diag(m, m, I_z), C(nu) of a hull with its centre of gravity at the origin, D = diag(d).
class Barge final : public usv::VesselModel {
 public:
  Barge(double mass, double inertia, const usv::Vec3& damping) : mass_(mass), inertia_(inertia), damping_(damping) {}
  void evaluate(double, const usv::Vec3& nu, usv::RigidBodyTerms& out) const override {
    out.inertia = usv::Vec3(mass_, mass_, inertia_).asDiagonal();
    out.coriolis << 0.0, 0.0, -mass_ * nu[1], 0.0, 0.0, mass_ * nu[0], mass_ * nu[1], -mass_ * nu[0], 0.0;
    out.damping = damping_.asDiagonal();
  }

 private:
  double mass_, inertia_;
  usv::Vec3 damping_;
};

struct BargeParameters {
  double mass = 50.0, yaw_inertia = 5.0;
  usv::Vec3 linear_damping;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("mass", mass, "50", "test-barge: mass", "kg").above(0.0);
    a.real("yaw_inertia", yaw_inertia, "5", "test-barge: yaw moment of inertia", "kg m^2").above(0.0);
    a.vec3("linear_damping", linear_damping, "5, 10, 2", "test-barge: linear damping", "N s/m, N s/m, N m s").above(0.0);
  }
};

usv::VesselFactory barge_factory() {
  return usv::vessel_factory<BargeParameters>("test-barge", "a symmetric hull with linear damping",
                                              [](const BargeParameters& p) {
                                                usv::VesselModels models;
                                                models.plant = std::make_unique<Barge>(p.mass, p.yaw_inertia,
                                                                                       p.linear_damping);
                                                models.nominal = std::make_unique<Barge>(p.mass, p.yaw_inertia,
                                                                                         p.linear_damping);
                                                return models;
                                              });
}

}  // namespace

USVTRACK_REGISTER_REFERENCE(station_factory)
USVTRACK_REGISTER_VESSEL(barge_factory)
