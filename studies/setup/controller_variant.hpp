#pragma once
// A controller of a comparison, with some of its own keys set: "ai-ftsmc" as configured, or
// "ai-ftsmc[anti_windup=back_calculation,anti_windup_gain=2]", the same controller with those
// keys of its section ([ai-ftsmc] of the config) set for this run only; a vector value goes in
// parentheses: ftsmc[anti_windup=clamp,integral_limit=(3,3,1)]. A comparison can so hold the
// as-written law beside its variants (section 5.2 of reproduce).
#include <string>
#include <vector>

namespace usv {

struct ControllerVariant {
  std::string label;       // the text as given, trimmed
  std::string controller;  // the registered name
  std::vector<std::string> overrides;  // "ai-ftsmc.anti_windup=back_calculation", ...
  std::string folder;      // a folder name for its run: "ai-ftsmc", "ai-ftsmc_anti_windup-back_calculation..."
};

// Parses one entry. Throws ConfigError on a malformed text or a key outside the controller's
// section; whether the controller and keys exist is checked when the runs are resolved.
ControllerVariant parse_controller_variant(const std::string& text);
// Splits a comma-separated list, keeping the commas inside [...].
std::vector<std::string> split_controller_list(const std::string& text);
// For tables: "AI-FTSMC" or "AI-FTSMC [anti_windup=back_calculation, anti_windup_gain=2]".
std::string variant_display_name(const std::string& label);
// The registered controller of a label ("ai-ftsmc" of "ai-ftsmc[...]").
std::string variant_controller(const std::string& label);

}  // namespace usv
