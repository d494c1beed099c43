#pragma once
// The framework's anti-windup keys (controllers/anti_windup.hpp) for a Python controller that
// declares states to protect (its class's anti_windup = "integral", "estimate" or both): the same
// keys, checks and report as a C++ law that holds an AntiWindupParameters.
#include <vector>

#include "usvtrack/controllers/anti_windup.hpp"
#include "usvtrack/core/parameters.hpp"

namespace usv::python {

// The keys of the group for these states, relative to the law's section.
std::vector<ParameterSpec> windup_specs(const WindupStates& states);
// The group read from the law's section (with its check: clamp needs integral_limit).
AntiWindupParameters read_windup(const WindupStates& states, const ParameterView& view);
// Its report for summary.json's controller_parameters.
ParameterReport windup_report(const WindupStates& states, const AntiWindupParameters& p);

}  // namespace usv::python
