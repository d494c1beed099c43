#pragma once
// The plan of `usvtrack reproduce` (configs/reproduce.ini): the studies of the paper's
// section 5, in order, each with its scenario, controllers or grid, and the published
// numbers it is held against. Format:
//   [reproduce]
//   studies = NAME, NAME, ...               (the order of the report)
//   [NAME]                                  (no '.' in the name)
//   title = ...
//   kind = compare | sweep
//   config = paper-5.1.ini                  (relative to the plan's folder)
//   controllers = a, b, c                   (compare)
//   controller = a                          (sweep)
//   grid = KEY=V1;V2;...                    (sweep; the syntax of --grid)
//   cases = 1, 2, ...                       (sweep: the paper's case number of each value)
//   set.KEY = VALUE                         (an override of the scenario)
//   table.iae = 2 / table.itae = 3          (compare: the paper's table numbers)
//   paper.iae.CONTROLLER = x, y, psi        (compare: published numbers)
//   paper.itae.CONTROLLER = x, y, psi
//   figures = 4:trajectory, 5:errors, ...   (the paper's figure number : scripts/plot.py's name)
//   claims.proposed = NAME                  (compare: the paper's comparative claims,
//   claims.iae.BASELINE = x, y, psi          studies/claims/comparative_claims.hpp: the proposed law's
//   claims.itae.BASELINE = x, y, psi         run, the claimed reductions in percent against each
//   claims.seeds = N                         baseline controller, and the seas of a Monte Carlo of them)
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "usvtrack/core/types.hpp"
#include "usvtrack/studies/claims/comparative_claims.hpp"

namespace usv {

struct PlannedStudy {
  std::string name, title, kind, config;  // config: resolved path
  std::string config_name;                // as written in the plan
  std::vector<std::string> controllers;   // compare; sweep: one
  std::string grid;
  std::string grid_origin;  // where the plan gives it ("reproduce.ini:12"), for messages
  std::vector<std::string> cases;
  std::vector<std::string> overrides;
  std::string iae_table, itae_table;
  std::map<std::string, Vec3> paper_iae, paper_itae;
  std::vector<std::pair<std::string, std::string>> figures;  // (number, plot name)
  ComparativeClaimPlan claims;
};

struct ReproducePlan {
  std::string path;
  std::vector<PlannedStudy> studies;
};

// Throws ConfigError naming the file, the key and what is allowed.
ReproducePlan read_reproduce_plan(const std::string& path);

}  // namespace usv
