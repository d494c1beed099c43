#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "usvtrack/studies/claims/claims_report.hpp"

using namespace usv;

TEST_CASE("a claim's numbers read with four significant digits and a zero of either sign reads as 0") {
  CHECK(claim_number(0.009999999999999998) == "0.01");
  CHECK(claim_number(18.02499999999997) == "18.02");
  CHECK(claim_number(-0.0) == "0");
  CHECK(claim_number(0.0) == "0");
  CHECK(claim_number(-7.956432e-06) == "-7.956e-06");
  CHECK(claim_number(-2e-320) == "-2e-320");  // small is not zero
  CHECK(claim_number(std::numeric_limits<double>::quiet_NaN()) == "-");
  CHECK(claim_number(-std::numeric_limits<double>::infinity()) == "-inf");
}

TEST_CASE("claims.md shows no negative zero margin and lists a confirmation's runs") {
  ClaimResult held;
  held.name = "lemma2.V2.x";
  held.verdict = Verdict::holds;
  held.margin = -0.0;
  held.margin_unit = "relative";
  ClaimResult numerical;
  numerical.name = "theorem1.sliding_mode";
  numerical.verdict = Verdict::numerical;
  numerical.margin = -1.78;
  Confirmation conf;
  conf.rule = "the rule";
  conf.conclusion = "numerical";
  for (double rtol : {1e-3, 1e-4}) {
    ConfirmationRun r;
    r.rtol = rtol;
    r.verdict = rtol > 5e-4 ? Verdict::violated : Verdict::holds;
    r.excess = rtol > 5e-4 ? 1.78 : 0.0;
    conf.runs.push_back(r);
  }
  numerical.confirmation = conf;
  std::ostringstream md, json;
  write_claims_markdown(md, "t", {}, {held, numerical});
  write_claims_json(json, {}, {held, numerical});
  CHECK(md.str().find("| 0 relative |") != std::string::npos);
  CHECK(md.str().find("-0") == std::string::npos);
  CHECK(md.str().find("rtol 0.001, atol 0, step 0 s, output every 0 s: violated, excess 1.78") != std::string::npos);
  CHECK(md.str().find("1 numerical") != std::string::npos);
  CHECK(json.str().find("\"conclusion\":") != std::string::npos);
  CHECK(json.str().find("\"numerical\": 1") != std::string::npos);
}
