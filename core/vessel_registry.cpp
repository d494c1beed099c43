#include "usvtrack/core/vessel_registry.hpp"

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_parts.hpp"

namespace usv {

template <>
VesselRegistry& VesselRegistry::instance() {
  static VesselRegistry registry({"vessel model", "vessel", "model"});
  return registry;
}

VesselModels make_vessel(const std::string& model, const ParameterValues& values) {
  const auto& registry = VesselRegistry::instance();
  const auto& factory = registry.require(model, "vessel model");
  const ParameterView view(values, registry.layout().shared_section + ".");
  if (const auto origin = registry.origin(model))
    return make_user_vessel(*origin, [&] { return factory.create(view); });
  VesselModels models = factory.create(view);
  if (!models.plant || !models.nominal)
    throw ConfigError("vessel model '" + model + "' made no " + (models.plant ? "nominal model" : "plant") +
                      "; a vessel factory returns both");
  return models;
}

}  // namespace usv
