#include "usvtrack/core/registry.hpp"

namespace usv {

std::vector<ParameterSpec> keyed_parameter_specs(const KindLayout& layout, const std::string& name,
                                                 const std::vector<ParameterSpec>& relative) {
  std::vector<ParameterSpec> out;
  for (auto spec : relative) {
    if (layout.has_shared_section()) {
      spec.key = layout.shared_section + "." + spec.key;
      also_needs(spec, when(layout.selector, {name}));  // and whatever condition of its own it has
    } else {
      spec.key = name + "." + spec.key;
    }
    out.push_back(std::move(spec));
  }
  return out;
}

namespace detail {

namespace {
// Barriers alive and registrations they dropped. Plugins are loaded from one thread, before
// any simulation starts, so plain integers suffice.
int barrier_depth = 0;
int barrier_dropped = 0;
}  // namespace

bool drop_direct_registration() {
  if (barrier_depth == 0) return false;
  ++barrier_dropped;
  return true;
}

DirectRegistrationBarrier::DirectRegistrationBarrier() {
  if (barrier_depth++ == 0) barrier_dropped = 0;
}
DirectRegistrationBarrier::~DirectRegistrationBarrier() { --barrier_depth; }
int DirectRegistrationBarrier::dropped() const { return barrier_dropped; }

}  // namespace detail

}  // namespace usv
