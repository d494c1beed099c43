#include "usvtrack/core/reference_registry.hpp"

#include <stdexcept>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/core/user_parts.hpp"

namespace usv {

template <>
ReferenceRegistry& ReferenceRegistry::instance() {
  static ReferenceRegistry registry({"reference", "reference", "type"});
  return registry;
}

std::unique_ptr<Reference> make_reference(const std::string& type, const ParameterValues& values) {
  const auto& registry = ReferenceRegistry::instance();
  const auto& factory = registry.require(type, "reference type");
  const ParameterView view(values, registry.layout().shared_section + ".");
  // A user's factory: its std::invalid_argument becomes a ConfigError naming it (core/user_code.hpp).
  if (const auto origin = registry.origin(type))
    return make_user_reference(*origin, [&] { return factory.create(view); });
  try {
    return factory.create(view);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("reference (type ") + type + "): " + e.what());
  }
}

}  // namespace usv
