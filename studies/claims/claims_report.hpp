#pragma once
// claims.json (one entry per claim: name, equations, measured, bound, verdict, margin) and
// claims.md (the same as a table).
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/studies/claims/claims.hpp"

namespace usv {

struct ClaimsHeader {
  std::vector<std::pair<std::string, std::string>> facts;  // controller, config, ... (text)
  std::vector<std::pair<std::string, double>> numbers;     // t_end, l estimated, ...
  std::vector<std::string> notes;                          // free text for claims.md
};

void write_claims_json(std::ostream& out, const ClaimsHeader& header, const std::vector<ClaimResult>& claims);
void write_claims_markdown(std::ostream& out, const std::string& title, const ClaimsHeader& header,
                           const std::vector<ClaimResult>& claims);

}  // namespace usv
