#pragma once
// --claim 'NAME=FORMULA' of verify and falsify: one rule for where the name ends.
#include <string>

#include "usvtrack/studies/claims/formula_claims.hpp"

namespace usv::cli {

// NAME is what a config's key may be (letters, digits, '_', '-', '.'), so the '=' of a '<=' in a
// claim given without its name is not taken for the separator. Throws ConfigError for an item
// without a name, showing the form.
FormulaClaimSpec parse_claim_option(const std::string& item, const std::string& option = "--claim");

}  // namespace usv::cli
