#pragma once
// What a Python usvtrack.Scenario holds: where its values came from (a config file, read once, and
// overrides, as `usvtrack run --config FILE --set key=value ...` takes them) and the values
// resolved and checked from them. The objects of a run (usv::Scenario) are built anew for each run, since
// one usv::Scenario serves one simulation at a time.
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"

namespace usv::python {

struct ScenarioSpec {
  std::string config_path;             // empty: no config file, every key at its default
  std::vector<std::string> overrides;  // "key=value", in the order given
  ParameterValues values;
  // The config as it was read when the Scenario was made: with_overrides() and the studies of
  // this Scenario resolve from it and read no file again.
  std::shared_ptr<const ScenarioSource> source;
};

}  // namespace usv::python
