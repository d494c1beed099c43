#pragma once
// The members of an ensemble as the runs of a study: the design's points (ensemble_design.hpp)
// turned into each member's values (ensemble_draws.hpp), and each member run once per controller
// of a paired comparison with the same values, so that the controllers meet the same conditions.
// Also the [ensemble] section of a config, where the draws can be written beside the scenario.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/setup/controller_variant.hpp"
#include "usvtrack/studies/drivers/ensemble_design.hpp"
#include "usvtrack/studies/drivers/ensemble_draws.hpp"
#include "usvtrack/studies/records/study_run.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"

namespace usv {

// A config's [ensemble] section: its lines (KEY ~ DISTRIBUTION, comments after '#' or ';' as in
// any INI line) with their origins ("file.ini:14"), and the config's text with those lines left
// blank, so that the scenario reads the rest with its line numbers unchanged.
struct EnsembleSection {
  std::vector<std::pair<std::string, std::string>> items;  // text, origin
  std::string scenario_text;
};
EnsembleSection split_ensemble_section(const std::string& text, const std::string& path);

struct EnsembleSpec {
  std::vector<DrawnKey> drawn;
  EnsembleDesign design = EnsembleDesign::random;
  std::size_t members = 0;
  std::uint64_t seed = 0;
  std::vector<ControllerVariant> controllers;  // empty: the study's one controller
};

// The runs, member-major: member i's label is i zero-padded to the width of the last member
// ("007"), with the controller's label after a space in a paired comparison; its folder runs/007/
// (runs/007/<controller folder>/ in a paired comparison). Each run's parameters are member,
// controller (paired) and the drawn values by name; a drawn integer is set as that integer, a
// component of a 3-vector with the vector's other components as `base` has them. A run sets the
// draws that act on it (why_unused): a gain of one controller acts on that controller's runs, and
// the other controllers run at their own. Every run's values are resolved here, so a drawn value a
// key refuses, or a draw that acts on no run at all, is a ConfigError naming the draw (and the
// member) before anything runs.
std::vector<StudyRunSpec> ensemble_runs(const EnsembleSpec& spec, const ScenarioSource& config,
                                        const std::vector<std::string>& base_overrides, const OverrideOrigins& origins);

}  // namespace usv
