#pragma once
// A study resolved and checked once, as one value: the config read once (its path, text and keys,
// with the schema: a ScenarioSource), the study's own overrides with where each came from, its runs
// (a compare's listed specs, a sweep's grid axes, a Monte Carlo study's seed range), the output
// folder and the options. The front ends make it through the plan functions of
// studies/drivers/study_plans.hpp; execute_study, the journal's fingerprint, the output size check,
// the drivers' tables and the MPI ranks (studies/execution/messages.hpp) consume it, and none of
// them reads the config again.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/run_list.hpp"
#include "usvtrack/studies/execution/study_runner.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"

namespace usv {

// A key the study sets for every run.
struct StudyOverride {
  std::string key;
  std::string value;
  // How the front end names it: the option ("--set", "--controller") in the message of a key that
  // acts on no run, and `origin` ("--set KEY", "--controller") in that of a value the key refuses.
  std::string option = "--set";
  std::string origin;
  // Set by the study itself, not given (a Monte Carlo study's output.errors = true): it need not act.
  bool implied = false;

  std::string item() const { return key + "=" + value; }  // as --set takes it
};

// The seeds of a Monte Carlo study: first .. first + count - 1 of the seed key.
struct SeedRange {
  std::string key;
  long first = 1;
  long count = 0;
  long last() const { return first + (count - 1); }  // checked not to overflow by the plan
};

// An ensemble's members (plan_ensemble, studies/drivers/study_plans.hpp): its runs are member-major,
// every controller of a paired comparison on each member in turn (run i: member i / C, controller
// i % C), and each run's spec lists its member, its controller and the values it drew as parameters.
struct EnsembleLayout {
  std::size_t members = 0;
  std::vector<std::string> controllers;  // the labels of a paired comparison, the first the reference; empty: one
  std::vector<std::string> drawn;        // the drawn names ("initial.eta.x"), runs.csv's columns
  std::vector<std::string> claims;       // "A reduces METRIC by at least P% against B", as given
  std::string design;                    // "random", "lhs", "sobol", "saltelli"
  std::size_t base_points = 0;           // saltelli: N, members = N (drawn + 2), member j (drawn + 2) + r; else 0
  unsigned long long seed = 0;           // the study seed the design follows from
  std::size_t controller_count() const { return controllers.empty() ? 1 : controllers.size(); }
};

struct StudyPlan {
  std::string kind;  // "compare", "sweep", "montecarlo", "ensemble" (reproduce: "compare-seas", ...)
  std::shared_ptr<const ScenarioSource> config;
  std::vector<StudyOverride> overrides;  // in the order study.json lists them
  std::string controller;                // a sweep's or Monte Carlo study's one controller (empty: the config's)
  StudyRuns runs;
  std::optional<SeedRange> seeds;        // a Monte Carlo study's
  std::optional<EnsembleLayout> ensemble;  // an ensemble's
  std::string out_dir;
  StudyOptions options;

  const std::string& config_path() const;                // empty: no config file
  std::vector<std::string> override_items() const;       // "key=value", in order
  OverrideOrigins override_origins() const;              // key -> origin, where not "--set KEY"
  // The values every run starts from: the config with the study's overrides (no run's own keys).
  ParameterValues base_values() const;
};

// The plan of these listed runs over a config read once (reproduce's repeated comparisons, tests).
StudyPlan listed_study_plan(std::shared_ptr<const ScenarioSource> config, const std::vector<std::string>& overrides,
                            std::vector<StudyRunSpec> runs, const std::string& out_dir, const StudyOptions& options);

// StudyOverrides of "key=value" items as --set gives them; throws ConfigError for an item without '='.
std::vector<StudyOverride> set_overrides(const std::vector<std::string>& items, const std::string& option = "--set");

}  // namespace usv
