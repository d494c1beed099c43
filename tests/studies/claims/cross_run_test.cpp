// studies/claims/cross_run: the predefined-time property across runs says what its verdict means:
// a run that did not settle has no margin (never an infinite one), and a violated claim never
// carries a margin that says it held.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/studies/claims/claims_report.hpp"
#include "usvtrack/studies/claims/cross_run.hpp"

using namespace usv;

namespace {

RunSummary run(std::string folder, std::optional<double> settled, double T, std::optional<bool> within = std::nullopt) {
  RunSummary r;
  r.folder = std::move(folder);
  r.status = RunStatus::completed;
  r.convergence_time_overall = settled;
  r.predefined_time = T;
  r.duration = 10.0;
  r.converged_within_T = settled ? std::optional<bool>(*settled <= T) : within;
  return r;
}

bool says(const ClaimResult& c, const std::string& words) { return c.note.find(words) != std::string::npos; }

}  // namespace

TEST_CASE("runs that did not settle although outside their band after T violate the claim with an unknown margin") {
  // Every run unsettled: this was "violated, margin inf s".
  const ClaimResult none = evaluate_predefined_time_property({run("a", std::nullopt, 1.0, false),
                                                              run("b", std::nullopt, 2.0, false)});
  CHECK(none.verdict == Verdict::violated);
  CHECK(std::isnan(none.margin));
  CHECK_FALSE(none.time);
  CHECK(says(none, "a (did not settle: outside its band after T = 1 s)"));
  CHECK(says(none, "the margin is not known"));
  CHECK(none.measured[3] == std::pair<std::string, double>{"runs_not_settled", 2.0});
  // One settled in time beside one unsettled: the settled run's room is not the claim's margin.
  const ClaimResult mixed = evaluate_predefined_time_property({run("a", 0.5, 1.0), run("b", std::nullopt, 1.0, false)});
  CHECK(mixed.verdict == Verdict::violated);
  CHECK(std::isnan(mixed.margin));
  CHECK(says(mixed, "tightest settled run: a (T - t_s = 0.5 s)"));
  // Late runs that all settled: the margin is known and negative.
  const ClaimResult late = evaluate_predefined_time_property({run("a", 0.5, 1.0), run("b", 1.25, 1.0)});
  CHECK(late.verdict == Verdict::violated);
  CHECK(late.margin == Approx(-0.25));
  REQUIRE(late.time);
  CHECK(*late.time == Approx(1.25));
}

TEST_CASE("runs that cannot tell leave the claim not reached, with no margin, naming them") {
  const ClaimResult c = evaluate_predefined_time_property({run("a", 0.5, 1.0), run("short", std::nullopt, 1.0)});
  CHECK(c.verdict == Verdict::not_reached);
  CHECK(std::isnan(c.margin));
  CHECK(says(c, "1 run(s) cannot tell: short"));
  // A study's run that failed before writing its summary cannot tell either (its T is not known).
  RunSummary failed;
  failed.folder = "runs/1";
  failed.status = RunStatus::failed;
  failed.has_summary = false;
  failed.reason = "cannot create 'runs/1'";
  const ClaimResult f = evaluate_predefined_time_property({run("runs/0", 0.5, 1.0), failed});
  CHECK(f.verdict == Verdict::not_reached);
  CHECK(says(f, "runs/1 (failed before writing its summary: cannot create 'runs/1')"));
  // Every run settled in time: the margin is the tightest run's.
  const ClaimResult holds = evaluate_predefined_time_property({run("a", 0.5, 1.0), run("b", 2.9, 3.0)});
  CHECK(holds.verdict == Verdict::holds_within_tolerance);
  CHECK(holds.margin == Approx(0.1));
}

TEST_CASE("a claims report writes a margin that is not finite as unknown, never as inf") {
  ClaimResult c;
  c.name = "sweep.predefined_time";
  c.verdict = Verdict::violated;
  c.margin = std::numeric_limits<double>::infinity();
  c.margin_unit = "s";
  std::ostringstream md, json;
  write_claims_markdown(md, "Cross-run claims", ClaimsHeader{}, {c});
  write_claims_json(json, ClaimsHeader{}, {c});
  CHECK(md.str().find("| [sweep.predefined_time](#sweep.predefined_time) | **violated** | - | - |") != std::string::npos);
  CHECK(md.str().find("inf") == std::string::npos);
  CHECK(md.str().find("- Margin:") == std::string::npos);
  CHECK(json.str().find("\"margin\": null") != std::string::npos);
}
