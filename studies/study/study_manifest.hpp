#pragma once
// study.json: what a study folder holds (its kind, config, the runs with their folders and
// parameters), so scripts/plot.py and readers find every run without guessing.
#include <string>
#include <vector>

#include "studies/study/study_runner.hpp"

namespace usv {

struct StudyManifest {
  std::string kind;    // "compare", "sweep" or "montecarlo"
  std::string config;  // the scenario file
  std::vector<std::string> overrides;
  std::vector<std::string> grid_keys;  // sweep axes, in order
};

std::string study_json(const StudyManifest& manifest, const std::vector<StudyRunSpec>& runs,
                       const std::vector<StudyRunResult>& results);

// Display name of a controller in tables: "pt-ntsmc" -> "PT-NTSMC",
// "adaptive-pt-ntsmc" -> "Adaptive PT-NTSMC".
std::string display_name(const std::string& controller);

}  // namespace usv
