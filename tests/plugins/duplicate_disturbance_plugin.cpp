// A plugin of two kinds: a reference with a fresh name and a disturbance named like the in-tree
// waves. The loader must refuse the plugin as a whole: the reference may not get in either.
#include <memory>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/reference_registry.hpp"

namespace {

class Origin final : public usv::Reference {
 public:
  usv::ReferenceSample at(double) const override { return {usv::Vec3::Zero(), usv::Vec3::Zero(), usv::Vec3::Zero()}; }
};

usv::ReferenceFactory fresh_reference_factory() {
  usv::ReferenceFactory f;
  f.name = "duplicate-test-origin";
  f.summary = "the origin";
  f.create = [](const usv::ParameterView&) -> std::unique_ptr<usv::Reference> { return std::make_unique<Origin>(); };
  return f;
}

usv::DisturbanceFactory taken_disturbance_factory() {
  usv::DisturbanceFactory f;
  f.name = "waves";
  f.summary = "no load";
  f.create = [](const usv::ParameterView&) -> std::unique_ptr<usv::Disturbance> {
    return std::make_unique<usv::NoDisturbance>();
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_REFERENCE(fresh_reference_factory)
USVTRACK_REGISTER_DISTURBANCE(taken_disturbance_factory)
