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

usv::ReferenceFactory station_factory() {
  usv::ReferenceFactory f;
  f.name = "station";
  f.summary = "hold a point and a heading";
  f.parameters = {usv::real_param("station_x", "1", "station: x", "m"), usv::real_param("station_y", "2", "station: y", "m"),
                  usv::real_param("station_heading", "0.5", "station: heading", "rad")};
  f.create = [](const usv::ParameterView& p) -> std::unique_ptr<usv::Reference> {
    return std::make_unique<Station>(usv::Vec3(p.real("station_x"), p.real("station_y"), p.real("station_heading")));
  };
  return f;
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

usv::VesselFactory barge_factory() {
  usv::VesselFactory f;
  f.name = "test-barge";
  f.summary = "a symmetric hull with linear damping";
  auto mass = usv::real_param("mass", "50", "test-barge: mass", "kg");
  auto inertia = usv::real_param("yaw_inertia", "5", "test-barge: yaw moment of inertia", "kg m^2");
  auto damping = usv::vec3_param("linear_damping", "5, 10, 2", "test-barge: linear damping", "N s/m, N s/m, N m s");
  f.parameters = {usv::above(mass, 0.0), usv::above(inertia, 0.0), usv::above(damping, 0.0)};
  f.create = [](const usv::ParameterView& p) {
    usv::VesselModels models;
    models.plant = std::make_unique<Barge>(p.real("mass"), p.real("yaw_inertia"), p.vec3("linear_damping"));
    models.nominal = std::make_unique<Barge>(p.real("mass"), p.real("yaw_inertia"), p.vec3("linear_damping"));
    return models;
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_REFERENCE(station_factory)
USVTRACK_REGISTER_VESSEL(barge_factory)
