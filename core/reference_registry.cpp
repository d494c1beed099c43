#include "usvtrack/core/reference_registry.hpp"

#include <stdexcept>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

template <>
ReferenceRegistry& ReferenceRegistry::instance() {
  static ReferenceRegistry registry({"reference", "reference", "type"});
  return registry;
}

std::unique_ptr<Reference> make_reference(const std::string& type, const ParameterValues& values) {
  const auto& registry = ReferenceRegistry::instance();
  const auto& factory = registry.require(type, "reference type");
  try {
    return factory.create(ParameterView(values, registry.layout().shared_section + "."));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("reference (type ") + type + "): " + e.what());
  }
}

}  // namespace usv
