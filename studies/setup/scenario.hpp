#pragma once
// A scenario: every value of one closed-loop run, checked against the schema, and the
// objects built from it (plant, nominal model, disturbance, reference, actuator, controller),
// each of a registered kind picked by name (vessel.model, reference.type, disturbance.type,
// controller.name).
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/actuator.hpp"
#include "usvtrack/core/closed_loop.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/reference.hpp"
#include "usvtrack/core/settling.hpp"
#include "usvtrack/core/vessel.hpp"
#include "usvtrack/integrators/simulator.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/key_use.hpp"  // why_unused, OverrideUse: the keys that act on a run
#include "usvtrack/studies/setup/scenario_settings.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"  // ScenarioSource: a config read once

namespace usv {

// The schema of every key: the scenario's own and those of every registered controller
// and disturbance (each under its own section).
ParameterSchema scenario_schema();

// Config file plus "key=value" overrides, resolved and checked. config_path is a path as
// config_path_argument (studies/storage/data_files.hpp) resolved what the user gave, or empty
// for no config file: a front end never passes the user's text on unchecked, so that an empty
// path is refused rather than read as "no file". Throws ConfigError naming the key or file, the
// value and what is allowed; an override is named "--set KEY" unless origins say otherwise.
ParameterValues load_scenario_values(const std::string& config_path, const std::vector<std::string>& overrides,
                                     const OverrideOrigins& origins = {});
// A note for the user when the values come from no config file, or from one that sets no key: the
// run then takes every default without a word otherwise. Empty when there is nothing to say, and
// for values rerun from a summary (its note, if any, is the original's: config_source_note(provenance)).
std::string config_source_note(const ParameterValues& values);
std::string config_source_note(const ValuesProvenance& provenance);

// The key of a --set item "key=value" (the whole item when it has no '=').
std::string override_key(const std::string& item);
// The first item of overrides that sets key, or nullptr.
const std::string* find_override(const std::vector<std::string>& overrides, const std::string& key);

// The time of the controller's one time event with the role settling_bound (core/events.hpp), if
// it declares one; std::runtime_error for a law that declares two (a fault of the law).
std::optional<double> settling_bound(const Controller& controller);

class Scenario {
 public:
  explicit Scenario(const ParameterValues& values);  // throws ConfigError

  const ParameterValues& values() const { return values_; }
  // The scenario's own sections, read once from the values (scenario_settings.hpp).
  const ScenarioSettings& settings() const { return settings_; }
  const std::string& controller_name() const { return controller_name_; }
  const ClosedLoop& loop() const { return *loop_; }
  const Controller& controller() const { return *controller_; }
  const VesselModel& plant() const { return *plant_; }      // vessel.model with its variations
  const VesselModel& nominal() const { return *nominal_; }  // what the controller knows of it
  const Disturbance& disturbance() const { return *disturbance_; }
  const OceanCurrent* current() const { return current_.get(); }  // null: still water
  const Reference& reference() const { return *reference_; }
  const SimulationSpan& span() const { return span_; }
  const Actuator& actuator() const { return *actuator_; }
  const StateEstimator* estimator() const { return estimator_.get(); }  // null: the law reads the measurement
  // The settling rule of simulation.* (core/settling.hpp): the hold time, the controller's
  // settling bound T (its time event with the role settling_bound, whatever its name) and the
  // after-T window.
  const SettlingOptions& settling_options() const { return settling_; }
  const SolverOptions& solver_options() const { return settings_.solver; }
  const Vec3& eta0() const { return settings_.initial.eta; }
  const Vec3& nu0() const { return settings_.initial.nu; }
  std::vector<double> initial_state() const { return loop_->initial_state(span_.t0, eta0(), nu0()); }

 private:
  void add_environment();  // the current and the wind of settings_, around disturbance_

  ParameterValues values_;
  ScenarioSettings settings_;
  std::string controller_name_;
  SimulationSpan span_;
  SettlingOptions settling_;
  std::unique_ptr<VesselModel> plant_, nominal_;
  std::unique_ptr<OceanCurrent> current_;      // null: still water
  std::unique_ptr<Disturbance> disturbance_;  // disturbance.type's, with the wind and the current's signals if any
  std::unique_ptr<Reference> reference_;
  std::unique_ptr<Actuator> actuator_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<StateEstimator> estimator_;  // none unless estimator.type names one
  std::unique_ptr<ClosedLoop> loop_;
};

}  // namespace usv
