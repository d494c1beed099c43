#pragma once
// The plan functions: what a front end was given for a study (a request, in its own words)
// resolved and checked once into a StudyPlan (studies/execution/study_plan.hpp). The command line
// and the Python module call the same functions; each refusal is made here, once, and names the
// option or keyword that gave the value (PlanWords). The config is read once, here (or not at
// all, when the front end holds it already: a Python Scenario).
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/studies/execution/study_plan.hpp"

namespace usv {

// How a front end names what it gives a study, in the messages of the plan functions.
struct PlanWords {
  std::string set = "--set";                  // an override
  std::string controller = "--controller";    // a sweep's or Monte Carlo study's one controller
  std::string controllers = "--controllers";  // a compare's list
  std::string grid = "--grid";                // a sweep's axes (reproduce: its plan's line)
  std::string seeds = "--seeds";
  std::string first_seed = "--first-seed";
  std::string seed_key = "--seed-key";
  std::string vary = "--vary";                // an ensemble's draws
  std::string members = "--members";
  std::string design = "--design";
  std::string study_seed = "--seed";          // the seed an ensemble's design follows from
  std::string claim = "--claim";
  std::string assign = " ";                   // between a word and its value: "--seeds 0", "seeds = 0"
  std::string conflict = "command line";      // what a key given twice is said of

  std::string given(const std::string& word, const std::string& value) const { return word + assign + value; }
};

// The Python module's keywords (usvtrack.montecarlo(seeds=, first_seed=, seed_key=)); its overrides,
// grids and controller lists are named as the command line's, as the Scenario names its overrides.
PlanWords python_plan_words();

// What every study is given.
struct StudyRequest {
  std::string config;  // a path as config_path_argument resolved it, or empty: no config file
  std::shared_ptr<const ScenarioSource> source;  // a config read already: used instead of `config`
  std::vector<std::string> overrides;            // "key=value", as given
  std::string controller;                        // sweep, montecarlo: the controller (empty: the config's)
  std::string out_dir;
  StudyOptions options;  // jobs, progress, label, resume
};

struct CompareRequest : StudyRequest {
  std::vector<std::string> controllers;  // "name" or "name[key=value,...]", each label at most once
};

struct SweepRequest : StudyRequest {
  std::vector<std::string> grids;  // "KEY=VALUES" as --grid takes them (studies/execution/grid.hpp)
};

struct MonteCarloRequest : StudyRequest {
  long seeds = 0;
  long first_seed = 1;
  std::string seed_key;  // empty: "<disturbance.type>.seed"
};

// An ensemble: `members` members, each drawing the keys of `vary` (and of the config's [ensemble]
// section) by the design, run for the one controller or for each of `controllers` on the same
// draws (a paired comparison), whose `claims` are judged (studies/drivers/paired_comparison.hpp).
struct EnsembleRequest : StudyRequest {
  std::vector<std::string> vary;         // "KEY ~ DISTRIBUTION" (studies/drivers/ensemble_draws.hpp)
  long members = 0;
  std::string design = "random";         // random, lhs, sobol, saltelli (then members counts base points)
  long seed = 1;                         // the study seed
  std::vector<std::string> controllers;  // "name" or "name[key=value,...]"; empty: one controller
  std::vector<std::string> claims;       // "A reduces METRIC by at least P% against B"
};

// Each throws ConfigError for a request that cannot make a study: a config that does not read, a
// value a key refuses, a key given twice (two overrides, an override and a grid axis, the
// controller list's or the seed key set by an override), an empty or bad controller list, a bad
// grid, a seed count below 1, a seed range past the seed key's bounds or past the largest integer,
// a seed key that is unknown or not an integer key. The checks that need the runs (a key acting on
// no run, the output size) are check_study's (studies/execution/study_runner.hpp), made by
// execute_study before the first run.
StudyPlan plan_compare(const CompareRequest& request, const PlanWords& words = {});
StudyPlan plan_sweep(const SweepRequest& request, const PlanWords& words = {});
StudyPlan plan_montecarlo(const MonteCarloRequest& request, const PlanWords& words = {});
// Also refuses: fewer than one member or draw, a bad draw or design (naming the key, what is wrong
// and the allowed forms), a key drawn twice or drawn and set by an override, --controller with
// --controllers, a claim without a paired comparison or naming what it does not hold.
StudyPlan plan_ensemble(const EnsembleRequest& request, const PlanWords& words = {});

// Throws ConfigError when two overrides set one key, naming both as they were given.
void refuse_repeated_keys(const std::vector<StudyOverride>& overrides, const PlanWords& words = {});
// The overrides of "key=value" items and, when not empty, the controller as controller.name.
std::vector<StudyOverride> request_overrides(const std::vector<std::string>& items, const std::string& controller,
                                             const PlanWords& words = {});

}  // namespace usv
