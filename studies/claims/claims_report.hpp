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

// A number for reading: 4 significant digits ("18.02" for 18.02499999999997, "0.01" for
// 0.009999999999999998, "0" for -0); claims.json keeps every number exact.
std::string claim_number(double v);

void write_claims_json(std::ostream& out, const ClaimsHeader& header, const std::vector<ClaimResult>& claims);
void write_claims_markdown(std::ostream& out, const std::string& title, const ClaimsHeader& header,
                           const std::vector<ClaimResult>& claims);

}  // namespace usv
