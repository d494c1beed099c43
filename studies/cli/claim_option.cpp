#include "usvtrack/studies/cli/claim_option.hpp"

#include <algorithm>
#include <cctype>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv::cli {

FormulaClaimSpec parse_claim_option(const std::string& item, const std::string& option) {
  const auto eq = item.find('=');
  const std::string name = eq == std::string::npos ? std::string() : trim(item.substr(0, eq));
  const bool named = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!named)
    throw ConfigError(option + " '" + printable(item) + "': expected NAME=FORMULA, for example " + option +
                      " 'settled=always[T, t_end] abs(e_x) <= tol_x'");
  return {name, trim(item.substr(eq + 1)), option};
}

}  // namespace usv::cli
