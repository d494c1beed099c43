#include "usvtrack/core/disturbance_registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace usv {

DisturbanceRegistry& DisturbanceRegistry::instance() {
  static DisturbanceRegistry registry;
  return registry;
}

void DisturbanceRegistry::add(DisturbanceFactory factory) {
  if (factory.name.empty() || !factory.create)
    throw std::invalid_argument("a disturbance needs a name and a create function");
  if (find(factory.name))
    throw std::invalid_argument("a disturbance named '" + factory.name + "' is already registered");
  factories_.push_back(std::move(factory));
}

const DisturbanceFactory* DisturbanceRegistry::find(const std::string& name) const {
  auto it = std::find_if(factories_.begin(), factories_.end(), [&](const auto& f) { return f.name == name; });
  return it == factories_.end() ? nullptr : &*it;
}

std::vector<std::string> DisturbanceRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& f : factories_) out.push_back(f.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<ParameterSpec> DisturbanceRegistry::all_parameter_specs() const {
  std::vector<ParameterSpec> out;
  for (const auto& f : factories_) {
    for (auto spec : f.parameters) {
      spec.key = f.name + "." + spec.key;
      out.push_back(std::move(spec));
    }
  }
  return out;
}

namespace detail {
bool register_disturbance(DisturbanceFactory (*make)()) {
  DisturbanceRegistry::instance().add(make());
  return true;
}
}  // namespace detail

}  // namespace usv
