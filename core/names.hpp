#pragma once
// The one rule for names that enter the config and the outputs: the names of controllers,
// disturbances, references and vessel models (a config section, a selector's value, a compare
// study's run folder), their parameter keys (a variant's folder is made of them), the states and
// signals of a law or load a user brings (timeseries.csv's columns), and the studies of a
// reproduction plan (a folder each). Every front end checks its names here: the registry for in-tree
// parts, the plugin loader, the Python registration and compare's controller variants; no output
// path is built from a name that has not passed it.
#include <cstddef>
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

inline constexpr std::size_t max_name_length = 64;

// What is allowed, for messages: "1 to 64 characters: ASCII letters, digits, '-' and '_', the first
// a letter or digit".
std::string name_rule();

// Why name breaks the rule ("it contains '/'", "it starts with '.'", "it is empty", "it has 300
// characters, more than 64"), or an empty string when it is allowed.
std::string name_problem(const std::string& name);

// Throws ConfigError "<what> '<name>' is not allowed: <problem>; allowed: <rule>" when name breaks
// the rule (the name quoted printable and cut). what: "controller name", "parameter key", ...
void check_name(const std::string& what, const std::string& name);

}  // namespace usv
USVTRACK_API_END
