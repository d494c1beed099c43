#include "usvtrack/studies/drivers/ensemble_members.hpp"

#include <array>
#include <map>
#include <optional>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/setup/key_use.hpp"

namespace usv {

namespace {

// The line without a comment: '#' or ';' at its start or after a blank, as the INI reader has it.
std::string without_comment(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i)
    if ((line[i] == '#' || line[i] == ';') && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t'))
      return line.substr(0, i);
  return line;
}

std::string padded(std::size_t value, std::size_t width) {
  const std::string text = std::to_string(value);
  return std::string(width > text.size() ? width - text.size() : 0, '0') + text;
}

}  // namespace

EnsembleSection split_ensemble_section(const std::string& text, const std::string& path) {
  EnsembleSection out;
  bool inside = false;
  int line_no = 0;
  for (const std::string& raw : split_lines(text)) {
    ++line_no;
    const std::string line = trim(without_comment(raw));
    if (!line.empty() && line.front() == '[' && line.back() == ']') inside = trim(line.substr(1, line.size() - 2)) == "ensemble";
    if (inside) {
      if (!line.empty() && line.front() != '[') out.items.emplace_back(line, path + ":" + std::to_string(line_no));
      out.scenario_text += "\n";  // the line kept as a blank one: the scenario's line numbers stay
    } else {
      out.scenario_text += raw + "\n";
    }
  }
  return out;
}

std::vector<StudyRunSpec> ensemble_runs(const EnsembleSpec& spec, const ScenarioSource& config,
                                        const std::vector<std::string>& base_overrides, const OverrideOrigins& origins) {
  std::size_t dimensions = 0;
  std::vector<std::size_t> dimension_of(spec.drawn.size());
  for (std::size_t k = 0; k < spec.drawn.size(); ++k)
    if (spec.drawn[k].distribution.draws()) dimension_of[k] = dimensions++;
  const std::vector<double> points = design_points(spec.design, spec.members, dimensions, spec.seed);

  const ParameterValues base = config.resolve(base_overrides, origins);
  const ParameterSchema& schema = config.schema();
  // How each drawn key is named in a message of a value it refuses.
  std::map<std::string, std::string> drawn_origins;  // two components of one vector: both named
  for (const auto& d : spec.drawn) {
    auto& origin = drawn_origins[d.key];
    origin = origin.empty() ? d.origin : origin + " and " + d.origin;
  }
  OverrideOrigins member_origins = origins;
  for (const auto& [key, origin] : drawn_origins) member_origins[key] = origin;

  std::set<std::string> used;                 // drawn keys that act on some run
  std::map<std::string, std::string> unused;  // drawn key -> why it acts on the first run it does not
  const std::size_t width = std::to_string(spec.members == 0 ? 0 : spec.members - 1).size();
  const bool paired = !spec.controllers.empty();
  std::vector<StudyRunSpec> runs;
  runs.reserve(spec.members * (paired ? spec.controllers.size() : 1));
  for (std::size_t i = 0; i < spec.members; ++i) {
    StudyRunSpec member;
    member.label = padded(i, width);
    member.parameters.emplace_back("member", std::to_string(i));
    std::vector<std::pair<std::string, std::string>> drawn_values;
    std::map<std::string, std::array<std::string, 3>> vectors;  // a 3-vector key drawn by component
    for (std::size_t k = 0; k < spec.drawn.size(); ++k) {
      const DrawnKey& d = spec.drawn[k];
      const double u = d.distribution.draws() ? points[i * dimensions + dimension_of[k]] : 0.5;
      const DrawnValue v = draw_value(d.distribution, u, i);
      drawn_values.emplace_back(d.name, v.text);
      if (d.component >= 0) {
        auto [it, inserted] = vectors.try_emplace(d.key);
        if (inserted) {
          const Vec3 at_base = base.vec3(d.key);
          for (int c = 0; c < 3; ++c) it->second[c] = format_real(at_base[c]);
        }
        it->second[d.component] = v.text;
      } else if (v.integer && schema.find(d.key)->kind == ValueKind::integer) {
        member.integers.emplace_back(d.key, *v.integer);
      } else {
        member.overrides.push_back(d.key + "=" + v.text);
      }
    }
    for (const auto& [key, c] : vectors) member.overrides.push_back(key + "=" + c[0] + "," + c[1] + "," + c[2]);

    // Each run: the member's draws that act on it (a gain of one controller acts on that controller's
    // runs alone), resolved here with the draws named in the words that gave them.
    const auto add_run = [&](StudyRunSpec run, const std::vector<std::string>& own) {
      std::vector<std::string> items = base_overrides;
      items.insert(items.end(), own.begin(), own.end());
      items.insert(items.end(), run.overrides.begin(), run.overrides.end());
      std::vector<IntegerSetting> integers;
      for (const auto& [key, value] : run.integers) integers.push_back({key, value, member_origins[key]});
      const ParameterValues values = [&] {
        try {
          return config.resolve(items, member_origins, integers);
        } catch (const ConfigError& e) {
          throw ConfigError("ensemble member " + std::to_string(i) + ": " + e.what());
        }
      }();
      const auto acts = [&](const std::string& key) {
        std::optional<std::string> reason = why_unused(schema, values, key);
        if (!reason) used.insert(key);
        else unused.try_emplace(key, "on run '" + run.label + "' " + *reason);
        return !reason;
      };
      std::vector<std::string> overrides = own;
      for (const auto& item : run.overrides)
        if (acts(item.substr(0, item.find('=')))) overrides.push_back(item);
      run.overrides = std::move(overrides);
      std::erase_if(run.integers, [&](const auto& setting) { return !acts(setting.first); });
      runs.push_back(std::move(run));
    };

    if (!paired) {
      member.parameters.insert(member.parameters.end(), drawn_values.begin(), drawn_values.end());
      member.subdir = "runs/" + member.label;
      add_run(std::move(member), {});
      continue;
    }
    for (const auto& variant : spec.controllers) {
      StudyRunSpec run = member;
      run.label = member.label + " " + variant.label;
      run.parameters.emplace_back("controller", variant.label);
      run.parameters.insert(run.parameters.end(), drawn_values.begin(), drawn_values.end());
      run.subdir = "runs/" + member.label + "/" + variant.folder;
      std::vector<std::string> own{"controller.name=" + variant.controller};
      own.insert(own.end(), variant.overrides.begin(), variant.overrides.end());
      add_run(std::move(run), own);
    }
  }
  // A draw that acts on no run at all is a mistake, as an explicit key that acts on nothing is.
  for (const auto& d : spec.drawn)
    if (!used.count(d.key))
      throw ConfigError(d.origin + ": '" + d.name + "' acts on no run of the ensemble: " + unused[d.key] +
                        "; allowed: keys that act on some run (usvtrack keys says when each acts)");
  return runs;
}

}  // namespace usv
