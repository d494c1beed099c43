#include "usvtrack/core/controller_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

ControllerRegistry& ControllerRegistry::instance() {
  static ControllerRegistry registry;
  return registry;
}

void ControllerRegistry::add(ControllerFactory factory) {
  if (factory.name.empty()) throw std::invalid_argument("a controller cannot be registered without a name");
  if (!factory.create) throw std::invalid_argument("controller '" + factory.name + "' has no create function");
  if (find(factory.name))
    throw std::invalid_argument("a controller named '" + factory.name + "' is already registered");
  factories_.push_back(std::move(factory));
}

const ControllerFactory* ControllerRegistry::find(const std::string& name) const {
  auto it = std::find_if(factories_.begin(), factories_.end(), [&](const auto& f) { return f.name == name; });
  return it == factories_.end() ? nullptr : &*it;
}

std::vector<std::string> ControllerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& f : factories_) out.push_back(f.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<ParameterSpec> ControllerRegistry::all_parameter_specs() const {
  std::vector<ParameterSpec> out;
  for (const auto& f : factories_) {
    for (auto spec : f.parameters) {
      spec.key = f.name + "." + spec.key;
      out.push_back(std::move(spec));
    }
  }
  return out;
}

std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup,
                                            const ParameterValues& values) {
  const auto* factory = ControllerRegistry::instance().find(name);
  if (!factory) {
    std::string known;
    for (const auto& n : ControllerRegistry::instance().names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown controller '" + printable(name) + "'; registered controllers: " + known);
  }
  return factory->create(setup, ParameterView(values, name + "."));
}

namespace detail {

namespace {
// Barriers alive and registrations they dropped. Plugins are loaded from one thread, before
// any simulation starts, so plain integers suffice.
int barrier_depth = 0;
int barrier_dropped = 0;
}  // namespace

bool register_controller(ControllerFactory (*make)()) {
  if (barrier_depth > 0) {
    ++barrier_dropped;
    return false;
  }
  ControllerRegistry::instance().add(make());
  return true;
}

DirectRegistrationBarrier::DirectRegistrationBarrier() {
  if (barrier_depth++ == 0) barrier_dropped = 0;
}
DirectRegistrationBarrier::~DirectRegistrationBarrier() { --barrier_depth; }
int DirectRegistrationBarrier::dropped() const { return barrier_dropped; }

}  // namespace detail

}  // namespace usv
