#pragma once
// falsify: a search for the setting of some config keys that minimises a claim's robustness
// (studies/claims/claim_run.hpp), in the manner of S-TaLiRo and Breach. Within the box of the
// keys' ranges (falsify_space.hpp), in three phases on a budget of runs and/or seconds:
//   initial  a space-filling design (Sobol or a Latin hypercube from --seed, ensemble_design.hpp),
//            its runs independent, so evaluated --jobs at a time;
//   global   NLopt's GN_DIRECT_L (the locally biased DIRECT of Gablonsky and Kelley): deterministic,
//            needs no random numbers and no gradient, and divides the box where it is most promising
//            or least explored; each step asks for one point, so its runs are sequential;
//   local    NLopt's LN_NELDERMEAD from the best point so far: robustness is a min/max of signals,
//            smooth only piecewise, which a simplex tolerates; sequential too.
// With stop_at_violation the search ends at the first run whose robustness is below 0. Every
// evaluation is appended to DIR/evaluations.csv as it finishes (the journal and the convergence
// table); a search stopped by a signal or a kill goes on with resume: the search is deterministic, so
// it asks for the same points again, and those the journal holds are taken from it, unrun.
// Writes DIR/search.json (what the search is), evaluations.csv, counterexample.ini (the best setting
// as a config `usvtrack run --config` reproduces, with the claim in [claims]), falsify.json and
// falsify.md (brief and full reports), map.csv (--map) and the figures (scripts/plot.py).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "usvtrack/studies/claims/formula_claims.hpp"
#include "usvtrack/studies/drivers/ensemble_design.hpp"
#include "usvtrack/studies/drivers/falsify_space.hpp"
#include "usvtrack/studies/execution/run.hpp"
#include "usvtrack/studies/setup/scenario_source.hpp"

namespace usv {

class Scenario;

struct FalsifyRequest {
  std::string config;                 // a config path, or empty: every key at its default
  std::vector<std::string> overrides; // "key=value" (--set, --controller as controller.name)
  OverrideOrigins origins;
  FormulaClaimSpec claim;
  std::vector<std::string> ranges;    // as --range gives them
  long budget_runs = 0;               // 0: no limit by runs
  double budget_seconds = 0.0;        // 0: no limit by time
  long initial = -1;                  // runs of the initial design; -1: a quarter of budget_runs (16 without)
  std::string design = "sobol";       // sobol or lhs
  long seed = 1;
  bool stop_at_violation = false;
  std::vector<std::string> map_keys;  // two of the searched keys, or none
  long map_points = 11;               // per axis
  unsigned jobs = 1;                  // runs at once in the initial design and the map (0: every core)
  bool resume = false;
};

// The request checked and resolved, before anything is written. Throws ConfigError naming what is
// wrong and what is allowed: no budget, a budget below 1 run or not above 0 s, a bad range or key, a
// claim that names an unknown signal, an initial design larger than the budget, --map keys that are
// not two searched keys, fewer than 2 map points, a corner of the box that a key refuses.
struct FalsifyPlan {
  FalsifyRequest request;
  std::shared_ptr<const ScenarioSource> source;
  std::shared_ptr<const SearchSpace> space;
  std::optional<CheckedFormulaClaim> claim;  // falsify's
  EnsembleDesign design = EnsembleDesign::sobol;
  long initial = 0, global = 0, local = 0;  // the runs of each phase (0 global/local: by time)
  std::optional<std::pair<std::size_t, std::size_t>> map;  // the two keys' indices
};
FalsifyPlan plan_falsify(const FalsifyRequest& request);
// The same checks for a search of another objective (fit): with_claim false takes no claim.
FalsifyPlan plan_search(const FalsifyRequest& request, bool with_claim);

// One evaluation of the search: the point, what its run gave.
struct FalsifyEvaluation {
  std::string phase;                // "initial", "global", "local"
  std::vector<std::string> values;  // the keys' values, as the overrides set them
  RunStatus status = RunStatus::not_run;
  std::string reason;
  double robustness = 0.0;          // of the claim on the run (+inf: decided by an empty window)
};

struct FalsifyResult {
  std::vector<FalsifyEvaluation> evaluations;
  std::optional<std::size_t> best;  // the completed evaluation of least robustness
  bool violated = false;            // its robustness is below 0
  double seconds = 0.0;             // this process's time on the search
  std::string stopped_by;           // "budget of runs", "budget of seconds", "violation found", "converged"
  std::size_t replayed = 0;         // evaluations taken from the journal (resume)
  std::string brief;                // the report in a sentence or two (falsify.md's first lines)
};

// Thrown when a signal stopped the search: the evaluations done are in DIR/evaluations.csv.
struct FalsifyInterrupted {
  int signal = 0;
};

// The search's machinery for another objective (fit): what one run gave, the value minimised.
struct SearchOutcome {
  RunStatus status = RunStatus::not_run;
  std::string reason;
  double value = 0.0;
};
// Called from several threads at once (the initial design): it must share nothing it writes.
using SearchObjective = std::function<SearchOutcome(const Scenario&)>;
struct SearchRun {
  FalsifyResult result;            // its evaluations' `robustness` holds the objective's value
  std::vector<double> best_unit;   // the best point in the unit box
};
// Writes search.json (or, resuming, checks it) and evaluations.csv, whose value column is value_name;
// objective_text (search.json's "objective", when not empty) says what else the objective depends on.
SearchRun run_search(const FalsifyPlan& plan, const std::string& out_dir, const SearchObjective& objective,
                     const std::string& value_name, const std::string& objective_text = "");

// Runs the search into out_dir (prepared by the caller; with request.resume it holds the journal of
// the same search, else ConfigError). Writes every file but the figures.
FalsifyResult run_falsify(const FalsifyPlan& plan, const std::string& out_dir);

// The config text of a setting: the config's keys, the request's overrides and the point's values,
// and the claim in [claims]; `usvtrack run --config` of it makes the same run.
std::string falsify_config_text(const FalsifyPlan& plan, const std::vector<std::string>& values,
                                const std::string& comment);

}  // namespace usv
