#include "python_windup.hpp"

#include "usvtrack/core/parameter_struct.hpp"

namespace usv::python {

namespace {

// AntiWindupParameters with the states fixed at compile time, as a struct of its own for the archives.
template <bool Integral, bool Estimate>
struct WindupGroup {
  AntiWindupParameters p;
  template <class Archive>
  void serialize(Archive& a) {
    p.serialize(a, WindupStates{.integral = Integral, .estimate = Estimate});
  }
  void check(const std::string& prefix) const { p.check(prefix); }
};

// f(group) for the group of these states (at least one of them).
template <class F>
auto with_group(const WindupStates& states, F&& f) {
  if (states.integral && states.estimate) return f(WindupGroup<true, true>{});
  if (states.integral) return f(WindupGroup<true, false>{});
  return f(WindupGroup<false, true>{});
}

bool any(const WindupStates& states) { return states.integral || states.estimate; }

}  // namespace

std::vector<ParameterSpec> windup_specs(const WindupStates& states) {
  if (!any(states)) return {};
  return with_group(states, [](auto group) { return parameter_specs<decltype(group)>(); });
}

AntiWindupParameters read_windup(const WindupStates& states, const ParameterView& view) {
  if (!any(states)) return {};
  return with_group(states, [&](auto group) { return read_parameters<decltype(group)>(view).p; });
}

ParameterReport windup_report(const WindupStates& states, const AntiWindupParameters& p) {
  if (!any(states)) return {};
  return with_group(states, [&](auto group) {
    group.p = p;
    return parameter_report(group);
  });
}

}  // namespace usv::python
