#include "usvtrack/studies/drivers/study_plans.hpp"

#include <limits>
#include <map>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/setup/controller_variant.hpp"
#include "usvtrack/studies/drivers/ensemble_members.hpp"
#include "usvtrack/studies/drivers/paired_comparison.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/studies/execution/grid.hpp"

namespace usv {

namespace {

// An override as the user gave it, quoted for a message: "--set k=v", "--controller NAME".
std::string given_text(const StudyOverride& o) {
  return o.origin.empty() ? o.option + " " + printable(o.item()) : o.origin + " " + printable(o.value);
}

// The first override the user gave for key, or nullptr.
const StudyOverride* given_override(const std::vector<StudyOverride>& overrides, const std::string& key) {
  for (const auto& o : overrides)
    if (o.key == key && !o.implied) return &o;
  return nullptr;
}

// What every plan shares: the config read once (or the one the front end holds), the overrides
// with their origins, no key given twice, and the values every run starts from resolved, so that a
// bad value is refused before anything is made.
StudyPlan plan_common(const StudyRequest& request, const std::string& kind, const PlanWords& words) {
  StudyPlan plan;
  plan.kind = kind;
  plan.config = request.source ? request.source : std::make_shared<const ScenarioSource>(request.config);
  plan.overrides = request_overrides(request.overrides, request.controller, words);
  refuse_repeated_keys(plan.overrides, words);
  plan.controller = request.controller;
  plan.out_dir = request.out_dir;
  plan.options = request.options;
  plan.options.kind = kind;
  return plan;
}

// A key the study sets itself unless the config or an override does (output.timeseries = false).
void imply_override(StudyPlan& plan, const std::string& key, const std::string& value) {
  if (given_override(plan.overrides, key) || plan.config->sets(key)) return;
  StudyOverride o;
  o.key = key;
  o.value = value;
  o.implied = true;
  plan.overrides.insert(plan.overrides.begin(), std::move(o));
}

}  // namespace

PlanWords python_plan_words() {
  PlanWords words;
  words.seeds = "seeds";
  words.first_seed = "first_seed";
  words.seed_key = "seed_key";
  words.vary = "vary";
  words.members = "members";
  words.design = "design";
  words.study_seed = "seed";
  words.claim = "claims";
  words.assign = " = ";
  return words;
}

std::vector<StudyOverride> request_overrides(const std::vector<std::string>& items, const std::string& controller,
                                             const PlanWords& words) {
  std::vector<StudyOverride> overrides = set_overrides(items, words.set);
  if (!controller.empty()) {
    StudyOverride o;
    o.key = "controller.name";
    o.value = controller;
    o.option = words.controller;
    o.origin = words.controller;
    overrides.push_back(std::move(o));
  }
  return overrides;
}

void refuse_repeated_keys(const std::vector<StudyOverride>& overrides, const PlanWords& words) {
  std::map<std::string, std::string> seen;  // key -> how it was first given
  // An option that names its key (--controller) is named first, as the user reads it.
  for (const bool named_option : {true, false})
    for (const auto& o : overrides) {
      if (o.implied || o.origin.empty() == named_option) continue;
      const auto [it, inserted] = seen.emplace(o.key, given_text(o));
      if (!inserted)
        throw ConfigError(words.conflict + ": config key '" + printable(o.key) + "' is given twice ('" + it->second +
                          "' and '" + given_text(o) + "'); allowed: each key once");
    }
}

StudyPlan plan_compare(const CompareRequest& request, const PlanWords& words) {
  if (const std::string* item = find_override(request.overrides, "controller.name"))
    throw ConfigError(words.conflict + ": '" + words.set + " " + printable(*item) +
                      "' would be replaced by each controller of the comparison; allowed: " + words.controllers +
                      " a,b,c");
  const std::vector<ControllerVariant> variants = check_controller_list(request.controllers, words.controllers);
  StudyRequest common = request;
  common.controller.clear();  // each entry of the list is the controller of its run
  StudyPlan plan = plan_common(common, "compare", words);
  plan.base_values();
  std::vector<StudyRunSpec> runs;
  for (const auto& v : variants) {
    StudyRunSpec spec;
    spec.label = v.label;
    spec.parameters = {{"controller.name", v.controller}};
    spec.overrides = {"controller.name=" + v.controller};
    spec.overrides.insert(spec.overrides.end(), v.overrides.begin(), v.overrides.end());
    spec.subdir = v.folder;
    runs.push_back(spec);
  }
  plan.runs = StudyRuns::listed(std::move(runs));
  return plan;
}

StudyPlan plan_sweep(const SweepRequest& request, const PlanWords& words) {
  StudyPlan plan = plan_common(request, "sweep", words);
  std::vector<GridAxis> axes = parse_grids(request.grids, plan.config->schema(), words.grid);
  for (const auto& axis : axes)
    if (const StudyOverride* o = given_override(plan.overrides, axis.key))
      throw ConfigError(words.conflict + ": config key '" + axis.key + "' is given by " + words.grid + " and by '" +
                        given_text(*o) + "'; allowed: one of them");
  plan.base_values();
  plan.options.axis_origin = words.grid;
  plan.runs = StudyRuns::grid(std::move(axes));
  return plan;
}

StudyPlan plan_montecarlo(const MonteCarloRequest& request, const PlanWords& words) {
  if (request.seeds < 1)
    throw ConfigError(words.given(words.seeds, std::to_string(request.seeds)) +
                      ": the number of realizations must be at least 1");
  StudyPlan plan = plan_common(request, "montecarlo", words);
  const ParameterSchema& schema = plan.config->schema();
  const ParameterValues base = plan.base_values();

  // The seed key: the one given, or the disturbance's own.
  std::string seed_key = request.seed_key;
  if (!seed_key.empty()) {
    if (!schema.find(seed_key))
      throw ConfigError(words.seed_key + ": unknown key '" + printable(seed_key) + "' (usvtrack keys lists every key)");
  } else {
    seed_key = base.text("disturbance.type") + ".seed";
    if (!schema.find(seed_key))
      throw ConfigError("the disturbance '" + base.text("disturbance.type") + "' has no key '" + seed_key +
                        "'; a Monte Carlo study needs a random disturbance, or name its seed key with " + words.seed_key);
  }
  // The study sets the seed key itself; an override of it would be overridden without a word.
  if (const StudyOverride* o = given_override(plan.overrides, seed_key))
    throw ConfigError(words.conflict + ": '" + given_text(*o) + "' sets the seed key '" + seed_key +
                      "', which the Monte Carlo study varies; allowed: " + words.first_seed +
                      " to choose the first seed");
  const ParameterSpec* spec = schema.find(seed_key);
  if (spec->kind != ValueKind::integer)
    throw ConfigError(words.seed_key + " '" + printable(seed_key) + "' is not an integer key (it is " + spec->allowed() +
                      "); allowed: an integer key such as waves.seed");
  // The ends of the range, computed as integers and checked against the key's bounds (which hold
  // for every seed between) in the words that gave them.
  if (request.first_seed > std::numeric_limits<long>::max() - (request.seeds - 1))
    throw ConfigError(words.first_seed + ": " + std::to_string(request.first_seed) + " + " +
                      std::to_string(request.seeds) + " seeds pass the largest integer; allowed: a first seed up to " +
                      std::to_string(std::numeric_limits<long>::max() - (request.seeds - 1)));
  SeedRange seeds{seed_key, request.first_seed, request.seeds};
  const auto check_seed = [&](long seed, const std::string& origin) {
    ParameterValues::resolve(schema, {{seed_key, std::to_string(seed)}}, {{seed_key, origin}});
  };
  check_seed(seeds.first, words.given(words.first_seed, std::to_string(seeds.first)));
  check_seed(seeds.last(), words.given(words.seeds, std::to_string(seeds.count)) + " from " +
                               words.given(words.first_seed, std::to_string(seeds.first)) + " (the last seed, " +
                               std::to_string(seeds.last()) + ")");

  // The product of a Monte Carlo study is its statistics and the summaries; every realization's
  // time series (4 MB for 50 s of paper-5.2) only when the config or an override asks for them. The
  // error envelope over the realizations is drawn from each run's errors.csv.
  imply_override(plan, "output.timeseries", "false");
  imply_override(plan, "output.errors", "true");

  GridAxis axis;
  axis.key = seed_key;
  axis.add_range(seeds.first, seeds.last());  // the two ends, not a value per realization
  plan.runs = StudyRuns::grid({axis});
  plan.seeds = seeds;
  plan.options.axis_origin = words.seeds + " (the seed key)";
  return plan;
}

StudyPlan plan_ensemble(const EnsembleRequest& request, const PlanWords& words) {
  if (request.members < 1)
    throw ConfigError(words.given(words.members, std::to_string(request.members)) +
                      ": the number of members must be at least 1");
  if (request.seed < 0)
    throw ConfigError(words.given(words.study_seed, std::to_string(request.seed)) +
                      ": the study seed must be a whole number from 0");
  const EnsembleDesign design = parse_ensemble_design(request.design, words.design);
  const bool paired = !request.controllers.empty();
  if (paired && !request.controller.empty())
    throw ConfigError(words.conflict + ": " + words.controller + " and " + words.controllers +
                      " exclude each other; allowed: " + words.controller + " NAME for one controller, " +
                      words.controllers + " A,B for a paired comparison");
  if (paired)
    if (const std::string* item = find_override(request.overrides, "controller.name"))
      throw ConfigError(words.conflict + ": '" + words.set + " " + printable(*item) +
                        "' would be replaced by each controller of the paired comparison; allowed: " +
                        words.controllers + " a,b");
  std::vector<ControllerVariant> variants;
  if (paired) {
    variants = check_controller_list(request.controllers, words.controllers);
    if (variants.size() < 2)
      throw ConfigError(words.controllers + ": a paired comparison needs at least two controllers, given " +
                        std::to_string(variants.size()) + "; allowed: " + words.controllers +
                        " A,B,... (or " + words.controller + " NAME for one)");
  }

  // The config's [ensemble] section holds draws too; the scenario reads the rest of the file.
  StudyRequest common = request;
  std::vector<std::pair<std::string, std::string>> draws;  // text, origin
  if (!common.source && !common.config.empty()) {
    EnsembleSection section = split_ensemble_section(
        read_input_file(common.config, {"config file", "an INI file", config_file_max_bytes, ""}), common.config);
    common.source = std::make_shared<const ScenarioSource>(
        ScenarioSource::from_text(common.config, std::move(section.scenario_text)));
    draws = std::move(section.items);
  }
  for (const auto& v : request.vary) draws.emplace_back(v, words.vary + " '" + printable(v) + "'");
  StudyPlan plan = plan_common(common, "ensemble", words);
  const ParameterSchema& schema = plan.config->schema();
  if (draws.empty())
    throw ConfigError("an ensemble draws at least one key; allowed: " + words.vary +
                      " 'KEY ~ DISTRIBUTION' or a line KEY ~ DISTRIBUTION in the config's [ensemble] section, with "
                      "DISTRIBUTION one of " + distribution_forms());

  EnsembleSpec spec;
  spec.design = design;
  spec.members = static_cast<std::size_t>(request.members);
  spec.seed = static_cast<std::uint64_t>(request.seed);
  spec.controllers = variants;
  std::map<std::string, std::string> drawn_at;  // name -> origin
  for (const auto& [text, origin] : draws) {
    DrawnKey d = parse_drawn_key(text, schema, origin);
    if (const auto [it, inserted] = drawn_at.emplace(d.name, origin); !inserted)
      throw ConfigError(origin + ": '" + d.name + "' is drawn twice (first by " + it->second +
                        "); allowed: one distribution per key");
    if (d.key == "controller.name")
      throw ConfigError(origin + ": the controller is not drawn; allowed: " + words.controllers +
                        " A,B for a paired comparison of controllers on the same members");
    if (const StudyOverride* o = given_override(plan.overrides, d.key))
      throw ConfigError(words.conflict + ": config key '" + d.key + "' is drawn by " + origin + " and set by '" +
                        given_text(*o) + "'; allowed: one of them");
    for (const auto& v : variants)
      for (const auto& item : v.overrides)
        if (item.substr(0, item.find('=')) == d.key)
          throw ConfigError(words.conflict + ": config key '" + d.key + "' is drawn by " + origin +
                            " and set by the controller '" + v.label + "' of " + words.controllers +
                            "; allowed: one of them");
    if (d.distribution.kind == DistributionKind::sequence &&
        d.distribution.first > std::numeric_limits<long>::max() - (request.members - 1))
      throw ConfigError(origin + ": '" + d.name + "': " + d.distribution.text + " over " +
                        std::to_string(request.members) + " members passes the largest integer; allowed: a first "
                        "value up to " + std::to_string(std::numeric_limits<long>::max() - (request.members - 1)));
    if (design == EnsembleDesign::saltelli && !d.distribution.draws())
      throw ConfigError(origin + ": '" + d.name + "' ~ " + d.distribution.text +
                        " differs on every member, so a Saltelli design's mixes would differ by more than their one "
                        "input; allowed with " + words.design + " saltelli: distributions that draw, integer(FIRST, "
                        "LAST) for a seed");
    spec.drawn.push_back(std::move(d));
  }
  if (design == EnsembleDesign::saltelli) spec.members = saltelli_members(spec.members, spec.drawn.size());

  EnsembleLayout layout;
  layout.members = spec.members;
  for (const auto& v : variants) layout.controllers.push_back(v.label);
  for (const auto& d : spec.drawn) layout.drawn.push_back(d.name);
  layout.design = design_name(design);
  if (design == EnsembleDesign::saltelli) layout.base_points = static_cast<std::size_t>(request.members);
  layout.seed = spec.seed;
  for (std::size_t k = 0; k < request.claims.size(); ++k) {
    const std::string origin = words.claim;
    if (!paired)
      throw ConfigError(origin + " '" + printable(request.claims[k]) + "': a claim compares controllers; allowed: " +
                        words.controllers + " A,B with the claim");
    parse_paired_claim(request.claims[k], layout.controllers, paired_metric_names(), origin);
    layout.claims.push_back(request.claims[k]);
  }

  // As a Monte Carlo study's: the statistics and the summaries, no time series unless asked for.
  imply_override(plan, "output.timeseries", "false");
  plan.runs = StudyRuns::listed(ensemble_runs(spec, *plan.config, plan.override_items(), plan.override_origins()));
  plan.ensemble = std::move(layout);
  plan.options.axis_origin = words.vary;
  return plan;
}

}  // namespace usv
