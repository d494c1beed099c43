#include "usvtrack/studies/drivers/reproduce_plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/controller_variant.hpp"

namespace usv {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (char c : text + ",") {
    if (c == ',') {
      const std::string item = trim(current);
      if (!item.empty()) out.push_back(item);
      current.clear();
    } else {
      current += c;
    }
  }
  return out;
}

}  // namespace

ReproducePlan read_reproduce_plan(const std::string& path) {
  const IniContents ini = read_ini_file(path, "reproduce plan");
  ReproducePlan plan;
  plan.path = path;
  const auto folder = std::filesystem::path(path).parent_path();
  auto where = [&](const std::string& key) {
    auto it = ini.origins.find(key);
    return it != ini.origins.end() ? it->second : path;
  };
  auto order = ini.values.find("reproduce.studies");
  if (order == ini.values.end()) throw ConfigError(path + ": missing 'studies' in section [reproduce]");

  std::set<std::string> listed;
  for (const auto& name : split_list(order->second)) {
    if (!listed.insert(name).second) throw ConfigError(where("reproduce.studies") + ": study '" + printable(name) + "' listed twice");
    check_name(where("reproduce.studies") + ": study name", name);  // the name of its folder
    PlannedStudy study;
    study.name = name;
    const std::string prefix = name + ".";
    for (const auto& entry : ini.values) {
      const std::string& key = entry.first;  // not a structured binding: clang 14 cannot capture one
      const std::string& value = entry.second;
      if (key.rfind(prefix, 0) != 0) continue;
      const std::string field = key.substr(prefix.size());
      auto vector_of = [&](const std::string& text) {
        auto v = parse_vec3(text);
        if (!v) throw ConfigError(where(key) + ": '" + printable(key) + "' = '" + printable(text) + "' is not three numbers x, y, psi");
        return *v;
      };
      if (field == "title") study.title = value;
      else if (field == "kind") study.kind = value;
      else if (field == "config") study.config_name = value;
      else if (field == "controllers" || field == "controller") study.controllers = split_controller_list(value);
      else if (field == "grid") {
        study.grid = value;
        study.grid_origin = where(key) + " (grid)";
      }
      else if (field == "cases") study.cases = split_list(value);
      else if (field == "table.iae") study.iae_table = value;
      else if (field == "table.itae") study.itae_table = value;
      else if (field.rfind("set.", 0) == 0) study.overrides.push_back(field.substr(4) + "=" + value);
      else if (field.rfind("paper.iae.", 0) == 0) study.paper_iae[field.substr(10)] = vector_of(value);
      else if (field.rfind("paper.itae.", 0) == 0) study.paper_itae[field.substr(11)] = vector_of(value);
      else if (field == "claims.proposed") study.claims.proposed = value;
      else if (field.rfind("claims.iae.", 0) == 0) study.claims.iae_reduction[field.substr(11)] = vector_of(value);
      else if (field.rfind("claims.itae.", 0) == 0) study.claims.itae_reduction[field.substr(12)] = vector_of(value);
      else if (field == "claims.seed_key") study.claims.seed_key = value;
      else if (field == "claims.seeds") {
        const auto n = parse_real(value);
        if (!n || *n < 0 || *n != std::floor(*n) || *n > 100000)
          throw ConfigError(where(key) + ": '" + printable(key) + "' = '" + printable(value) + "'; allowed: a whole number from 0 to 100000");
        study.claims.seeds = static_cast<long>(*n);
      }
      else if (field == "figures") {
        for (const auto& item : split_list(value)) {
          const auto colon = item.find(':');
          if (colon == std::string::npos)
            throw ConfigError(where(key) + ": figure '" + printable(item) + "' should read NUMBER:NAME, e.g. 4:trajectory");
          study.figures.emplace_back(trim(item.substr(0, colon)), trim(item.substr(colon + 1)));
        }
      } else {
        throw ConfigError(where(key) + ": unknown key '" + printable(field) + "' in study [" + name +
                          "]; allowed: title, kind, config, controllers, controller, grid, cases, set.KEY, "
                          "table.iae, table.itae, paper.iae.NAME, paper.itae.NAME, figures, claims.proposed, "
                          "claims.iae.NAME, claims.itae.NAME, claims.seeds, claims.seed_key");
      }
    }
    if (study.kind != "compare" && study.kind != "sweep")
      throw ConfigError(path + ": study [" + name + "]: kind '" + study.kind + "'; allowed: compare, sweep");
    if (study.config_name.empty()) throw ConfigError(path + ": study [" + name + "] names no config");
    if (study.controllers.empty()) throw ConfigError(path + ": study [" + name + "] names no controller");
    if (study.kind == "sweep" && study.controllers.size() != 1)
      throw ConfigError(path + ": sweep [" + name + "] takes one controller");
    if (study.kind == "sweep" && study.grid.empty()) throw ConfigError(path + ": sweep [" + name + "] has no grid");
    if (!study.claims.proposed.empty() &&
        std::find(study.controllers.begin(), study.controllers.end(), study.claims.proposed) == study.controllers.end())
      throw ConfigError(path + ": study [" + name + "]: claims.proposed = '" + study.claims.proposed +
                        "' is not one of its controllers");
    study.config = (folder / study.config_name).string();
    if (study.title.empty()) study.title = name;
    plan.studies.push_back(std::move(study));
  }
  if (plan.studies.empty()) throw ConfigError(path + ": [reproduce] studies lists no study");
  for (const auto& [key, value] : ini.values) {
    const std::string section = key.substr(0, key.find('.'));
    if (section != "reproduce" && !listed.count(section))
      throw ConfigError(where(key) + ": section [" + section + "] is not listed in [reproduce] studies");
  }
  return plan;
}

}  // namespace usv
