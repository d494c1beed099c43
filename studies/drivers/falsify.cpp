#include "usvtrack/studies/drivers/falsify.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/claims/claim_run.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/parallel_for.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/key_use.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/storage/csv_text.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/output_record.hpp"

namespace usv {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
// What the optimiser sees of a run that failed or whose claim was decided by an empty window: a
// value above any robustness a run of the box gives, so that the search moves away from it.
constexpr double unusable = 1e10;

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_real(v);
}

double number_of(const std::string& text) {
  if (text == "inf") return infinity;
  if (text == "-inf") return -infinity;
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(text.c_str(), nullptr);
}

std::vector<std::string> journal_header(const SearchSpace& space, const std::string& value) {
  std::vector<std::string> h{"evaluation", "phase"};
  for (const auto& k : space.keys()) h.push_back(k.drawn.name);
  for (const std::string& c : {std::string("status"), value, "best_" + value, std::string("reason")}) h.push_back(c);
  return h;
}

// What the search is, as search.json records it: a journal continues only the same search.
std::string search_text(const FalsifyPlan& plan, const std::string& objective) {
  const FalsifyRequest& r = plan.request;
  nlohmann::ordered_json j;
  j["command"] = "falsify";
  j["config"] = r.config;
  j["config_text"] = plan.source->text();
  j["overrides"] = r.overrides;
  j["claim"] = {{"name", r.claim.name}, {"formula", r.claim.formula}};
  j["ranges"] = r.ranges;
  j["budget_runs"] = r.budget_runs;
  j["budget_seconds"] = r.budget_seconds;
  j["initial_design"] = design_name(plan.design);
  j["initial_runs"] = plan.initial;
  j["global_runs"] = plan.global;
  j["local_runs"] = plan.local;
  j["global_method"] = "GN_DIRECT_L";
  j["local_method"] = "LN_NELDERMEAD";
  j["seed"] = r.seed;
  j["stop_at_violation"] = r.stop_at_violation;
  if (!objective.empty()) j["objective"] = objective;
  return j.dump(2) + "\n";
}

class Search {
 public:
  Search(const FalsifyPlan& plan, const std::string& out_dir, const SearchObjective& objective, const std::string& value)
      : plan_(plan), space_(*plan.space), dir_(out_dir + "/"), objective_(objective), value_(value) {
    const std::string journal = dir_ + "evaluations.csv";
    const std::string header = csv_line(journal_header(space_, value_));
    std::vector<std::string> kept;
    if (plan.request.resume) {
      std::ifstream in(journal);
      if (!in)
        throw ConfigError("--resume: '" + journal + "' is missing; allowed: --resume on the folder of a falsify "
                          "search that was stopped");
      std::string line, first;
      std::getline(in, first);
      if (first + "\n" != header)
        throw ConfigError("--resume: '" + journal + "' is the journal of a search of other keys");
      // Only whole lines: a kill may have cut the last one.
      std::stringstream rest;
      rest << in.rdbuf();
      const std::string text = rest.str();
      std::size_t at = 0;
      for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) {
        const std::string row = text.substr(at, nl - at);
        const std::vector<std::string> f = csv_cells(row);
        if (f.size() != journal_header(space_, value_).size()) break;
        FalsifyEvaluation e;
        e.phase = f[1];
        e.values.assign(f.begin() + 2, f.begin() + 2 + static_cast<long>(space_.dimensions()));
        const std::size_t s = 2 + space_.dimensions();
        e.status = run_status_named(f[s]).value_or(RunStatus::failed);
        e.robustness = number_of(f[s + 1]);
        e.reason = f[s + 3];
        replay_.push_back(std::move(e));
        kept.push_back(row + "\n");
      }
    }
    record_appended_file(journal);
    journal_.open(journal, std::ios::trunc);
    if (!journal_) throw IoError("cannot write '" + journal + "'");
    journal_ << header;
    for (const auto& row : kept) journal_ << row;
    journal_.flush();
    if (!journal_) throw IoError("cannot write '" + journal + "'");
  }

  FalsifyResult run() {
    const auto& r = plan_.request;
    const std::size_t d = space_.dimensions();
    // Initial design.
    if (plan_.initial > 0) {
      const std::vector<double> p =
          design_points(plan_.design, static_cast<std::size_t>(plan_.initial), d, static_cast<std::uint64_t>(r.seed));
      std::vector<std::vector<double>> points;
      for (long i = 0; i < plan_.initial; ++i)
        points.emplace_back(p.begin() + static_cast<long>(i * d), p.begin() + static_cast<long>((i + 1) * d));
      evaluate_batch(points, "initial");
    }
    // Global, then local.
    const double budget = r.budget_seconds;
    if (!stopped()) optimise(NLOPT_GN_DIRECT_L, "global", plan_.global, budget > 0 ? budget * 2.0 / 3.0 : 0.0);
    if (!stopped()) optimise(NLOPT_LN_NELDERMEAD, "local", plan_.local, budget);
    result_.seconds = elapsed();
    if (result_.stopped_by.empty() && r.budget_runs > 0 && static_cast<long>(result_.evaluations.size()) >= r.budget_runs)
      result_.stopped_by = "budget of runs";
    if (result_.stopped_by.empty()) result_.stopped_by = "converged";
    return std::move(result_);
  }

  const std::vector<double>& best_unit() const { return best_unit_; }

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  bool stopped() const { return !result_.stopped_by.empty(); }

  bool out_of_budget(double phase_seconds) {
    const auto& r = plan_.request;
    if (r.budget_runs > 0 && static_cast<long>(result_.evaluations.size()) >= r.budget_runs) {
      result_.stopped_by = "budget of runs";
      return true;
    }
    if (r.budget_seconds > 0 && elapsed() >= r.budget_seconds) {
      result_.stopped_by = "budget of seconds";
      return true;
    }
    return phase_seconds > 0 && elapsed() >= phase_seconds;
  }

  // The run of one point (thread-safe: nothing shared but the plan).
  FalsifyEvaluation evaluate_point(const std::vector<double>& unit, const std::string& phase) const {
    FalsifyEvaluation e;
    e.phase = phase;
    e.values = space_.texts(unit);
    std::vector<std::string> items = plan_.request.overrides;
    for (auto& o : space_.overrides(unit)) items.push_back(std::move(o));
    try {
      const Scenario scenario(plan_.source->resolve(items, plan_.request.origins));
      const SearchOutcome run = objective_(scenario);
      e.status = run.status;
      e.reason = run.reason;
      e.robustness = run.value;
    } catch (const ConfigError& err) {
      e.status = RunStatus::failed;
      e.reason = err.what();
      e.robustness = infinity;
    }
    return e;
  }

  // The evaluation the journal holds at this index, when it is this point's.
  std::optional<FalsifyEvaluation> replayed(const std::vector<double>& unit, const std::string& phase) {
    const std::size_t i = result_.evaluations.size();
    if (i >= replay_.size()) return std::nullopt;
    const std::vector<std::string> values = space_.texts(unit);
    if (replay_[i].values != values || replay_[i].phase != phase)
      throw ConfigError("--resume: evaluation " + std::to_string(i) + " of the journal is not the one this search "
                        "makes there; the folder holds another search (start it afresh with --force)");
    ++result_.replayed;
    return replay_[i];
  }

  void record(FalsifyEvaluation e, const std::vector<double>& unit) {
    const std::size_t i = result_.evaluations.size();
    const bool usable = e.status == RunStatus::completed && !std::isnan(e.robustness);
    if (usable && (!result_.best || e.robustness < result_.evaluations[*result_.best].robustness)) {
      result_.best = i;
      best_unit_ = unit;
    }
    const double best = result_.best ? (*result_.best == i ? e.robustness : result_.evaluations[*result_.best].robustness)
                                     : infinity;
    result_.violated = best < 0.0;
    if (i >= replay_.size()) {
      std::vector<std::string> row{std::to_string(i), e.phase};
      row.insert(row.end(), e.values.begin(), e.values.end());
      row.push_back(to_string(e.status));
      row.push_back(number_text(e.robustness));
      row.push_back(number_text(best));
      row.push_back(e.reason);
      journal_ << csv_line(row);
      journal_.flush();
      if (!journal_) throw IoError("cannot append to '" + dir_ + "evaluations.csv'");
      // From its first evaluation on, the folder holds a search to resume: what --force moved aside goes.
      if (i == replay_.size()) commit_output_dir_holding(dir_ + "evaluations.csv");
    }
    result_.evaluations.push_back(std::move(e));
    if (plan_.request.stop_at_violation && result_.violated) result_.stopped_by = "violation found";
  }

  void check_interrupt() const {
    if (interrupt_requested()) throw FalsifyInterrupted{interrupt_signal()};
  }

  // The points run --jobs at once; recorded in their order (the longest prefix that ran).
  void evaluate_batch(const std::vector<std::vector<double>>& points, const std::string& phase) {
    std::vector<std::optional<FalsifyEvaluation>> done(points.size());
    std::size_t from_journal = 0;
    for (; from_journal < points.size(); ++from_journal) {
      auto e = replayed(points[from_journal], phase);
      if (!e) break;
      record(std::move(*e), points[from_journal]);
    }
    const std::size_t allowed = points.size();  // the plan keeps the design within the budget of runs
    const auto& r = plan_.request;
    parallel_for(allowed - from_journal, plan_.request.jobs, [&](std::size_t k) {
      const std::size_t i = from_journal + k;
      if (interrupt_requested()) return;
      if (r.budget_seconds > 0 && elapsed() >= r.budget_seconds) return;
      done[i] = evaluate_point(points[i], phase);
    });
    for (std::size_t i = from_journal; i < allowed; ++i) {
      if (!done[i]) {
        check_interrupt();
        result_.stopped_by = "budget of seconds";
        return;
      }
      // The whole batch is kept even past a violation: its runs are done.
      record(std::move(*done[i]), points[i]);
    }
    if (stopped()) return;
    check_interrupt();
    if (r.budget_runs > 0 && static_cast<long>(result_.evaluations.size()) >= r.budget_runs)
      result_.stopped_by = "budget of runs";
  }

  struct Phase {
    Search* search;
    nlopt_opt opt;
    std::string name;
    long cap;
    long used = 0;
    double seconds;
    std::exception_ptr error;
  };

  static double objective(unsigned n, const double* x, double*, void* data) {
    auto* p = static_cast<Phase*>(data);
    try {
      return p->search->phase_value(*p, std::vector<double>(x, x + n));
    } catch (...) {
      // An exception may not cross NLopt's C code: kept, the search stopped, rethrown after.
      p->error = std::current_exception();
      nlopt_force_stop(p->opt);
      return unusable;
    }
  }

  double phase_value(Phase& p, const std::vector<double>& unit) {
    if (stopped() || (p.cap > 0 && p.used >= p.cap) || out_of_budget(p.seconds)) {
      nlopt_force_stop(p.opt);
      return unusable;
    }
    std::optional<FalsifyEvaluation> e = replayed(unit, p.name);
    if (!e) {
      check_interrupt();
      e = evaluate_point(unit, p.name);
    }
    ++p.used;
    const bool usable = e->status == RunStatus::completed && std::isfinite(e->robustness);
    const double value = usable ? e->robustness : e->robustness == -infinity ? -unusable : unusable;
    record(std::move(*e), unit);
    if (stopped()) nlopt_force_stop(p.opt);
    return value;
  }

  void optimise(nlopt_algorithm algorithm, const std::string& name, long cap, double seconds) {
    const auto& r = plan_.request;
    if (r.budget_runs > 0 && cap <= 0) return;
    const unsigned d = static_cast<unsigned>(space_.dimensions());
    nlopt_opt opt = nlopt_create(algorithm, d);
    if (!opt) throw IoError("NLopt could not create its optimiser");
    Phase p{this, opt, name, cap, 0, seconds, nullptr};
    const std::vector<double> lower(d, 0.0), upper(d, 1.0);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, &Search::objective, &p);
    if (cap > 0) nlopt_set_maxeval(opt, static_cast<int>(cap));
    std::vector<double> x = best_unit_.empty() ? std::vector<double>(d, 0.5) : best_unit_;
    if (algorithm == NLOPT_LN_NELDERMEAD) {
      nlopt_set_initial_step1(opt, 0.05);
      nlopt_set_xtol_abs1(opt, 1e-7);
    } else {
      nlopt_set_xtol_abs1(opt, 1e-9);
    }
    double f = 0.0;
    nlopt_optimize(opt, x.data(), &f);
    nlopt_destroy(opt);
    if (p.error) std::rethrow_exception(p.error);
  }

  const FalsifyPlan& plan_;
  const SearchSpace& space_;
  std::string dir_;
  std::vector<FalsifyEvaluation> replay_;
  std::ofstream journal_;
  FalsifyResult result_;
  std::vector<double> best_unit_;
  const SearchObjective& objective_;
  std::string value_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void write_text(const std::string& path, const std::string& text) { write_file_atomically(path, text); }

std::string claim_line(const FalsifyPlan& plan) { return plan.request.claim.name + " = " + plan.request.claim.formula; }

std::string budget_text(const FalsifyRequest& r) {
  std::string s;
  if (r.budget_runs > 0) s = std::to_string(r.budget_runs) + " runs";
  if (r.budget_seconds > 0) s += (s.empty() ? "" : " or ") + format_real(r.budget_seconds) + " s";
  return s;
}

// The map: robustness on a grid over two keys, the others at the best point.
void write_map(const FalsifyPlan& plan, const std::vector<double>& at, const std::string& dir) {
  // Plain names, not a structured binding: Clang 14 does not let the lambda below capture one.
  const std::size_t a = plan.map->first, b = plan.map->second;
  const SearchSpace& space = *plan.space;
  const std::size_t n = static_cast<std::size_t>(plan.request.map_points);
  std::vector<FalsifyEvaluation> cells(n * n);
  parallel_for(n * n, plan.request.jobs, [&](std::size_t c) {
    if (interrupt_requested()) return;
    std::vector<double> unit = at;
    unit[a] = static_cast<double>(c / n) / static_cast<double>(n - 1);
    unit[b] = static_cast<double>(c % n) / static_cast<double>(n - 1);
    std::vector<std::string> items = plan.request.overrides;
    for (auto& o : space.overrides(unit)) items.push_back(std::move(o));
    FalsifyEvaluation& e = cells[c];
    e.values = space.texts(unit);
    try {
      const Scenario scenario(plan.source->resolve(items, plan.request.origins));
      const ClaimRun run = run_claim(scenario, check_run_claim(scenario, plan.request.claim));
      e.status = run.status;
      e.robustness = run.robustness.value;
    } catch (const ConfigError& err) {
      e.status = RunStatus::failed;
      e.reason = err.what();
      e.robustness = infinity;
    }
  });
  if (interrupt_requested()) throw FalsifyInterrupted{interrupt_signal()};
  std::string text = csv_line({space.keys()[a].drawn.name, space.keys()[b].drawn.name, "status", "robustness", "holds"});
  for (const auto& e : cells)
    text += csv_line({e.values[a], e.values[b], to_string(e.status), number_text(e.robustness),
                      e.status == RunStatus::completed ? (e.robustness >= 0 ? "true" : "false") : ""});
  write_text(dir + "map.csv", text);
}

}  // namespace

SearchRun run_search(const FalsifyPlan& plan, const std::string& out_dir, const SearchObjective& objective,
                     const std::string& value_name, const std::string& objective_text) {
  const std::string search = search_text(plan, objective_text);
  const std::string dir = out_dir + "/";
  if (plan.request.resume) {
    std::ifstream in(dir + "search.json");
    std::stringstream held;
    held << in.rdbuf();
    if (!in || held.str() != search)
      throw ConfigError("--resume: '" + dir + "search.json' is not this search's (another config, range, budget or "
                        "seed); allowed: the same command that started it, with --resume");
  } else {
    write_text(dir + "search.json", search);
  }
  Search s(plan, out_dir, objective, value_name);
  SearchRun out;
  out.result = s.run();
  out.best_unit = s.best_unit();
  return out;
}

FalsifyPlan plan_falsify(const FalsifyRequest& request) { return plan_search(request, true); }

FalsifyPlan plan_search(const FalsifyRequest& request, bool with_claim) {
  FalsifyPlan plan;
  plan.request = request;
  FalsifyRequest& r = plan.request;
  if (r.budget_runs < 0)
    throw ConfigError("--budget-runs = " + std::to_string(r.budget_runs) + "; allowed: 1 or more runs");
  if (!(r.budget_seconds >= 0.0) || !std::isfinite(r.budget_seconds))
    throw ConfigError("--budget-seconds = " + number_text(r.budget_seconds) + "; allowed: a number of seconds above 0");
  if (r.budget_runs == 0 && r.budget_seconds == 0.0)
    throw ConfigError("no budget; allowed: --budget-runs N (N >= 1), --budget-seconds S (S > 0), or both (the search "
                      "ends at the first reached)");
  if (r.seed < 0) throw ConfigError("--seed = " + std::to_string(r.seed) + "; allowed: 0 or more");
  if (with_claim && r.claim.formula.empty())
    throw ConfigError("--claim: no claim to falsify; allowed: --claim 'NAME=FORMULA' (docs/OUTPUTS.md, \"Claims as "
                      "formulas\"), or one claim in the config's [claims] section");
  plan.design = parse_ensemble_design(r.design, "--design");
  if (plan.design == EnsembleDesign::saltelli)
    throw ConfigError("--design saltelli is for Sobol indices; allowed: sobol, lhs or random");

  plan.source = r.config.empty() ? std::make_shared<const ScenarioSource>() : std::make_shared<const ScenarioSource>(r.config);
  const ParameterValues base = plan.source->resolve(r.overrides, r.origins);
  std::vector<SearchKey> keys;
  for (const auto& text : r.ranges) keys.push_back(parse_search_key(text, plan.source->schema(), "--range"));
  plan.space = std::make_shared<const SearchSpace>(std::move(keys), base, "--range");
  const SearchSpace& space = *plan.space;

  // The corners of the box: every key's bounds must be values it takes, and every key must act.
  for (double u : {0.0, 1.0}) {
    std::vector<std::string> items = r.overrides;
    for (auto& o : space.overrides(std::vector<double>(space.dimensions(), u))) items.push_back(std::move(o));
    ParameterValues values = [&] {
      try {
        return plan.source->resolve(items, r.origins);
      } catch (const ConfigError& e) {
        throw ConfigError(std::string("--range: at the ") + (u == 0.0 ? "lower" : "upper") + " bounds of the box: " +
                          e.what());
      }
    }();
    for (const auto& k : space.keys())
      if (auto why = why_unused(plan.source->schema(), values, k.drawn.key))
        throw ConfigError(k.drawn.origin + ": '" + k.drawn.name + "' acts on no run: " + *why +
                          "; allowed: a key that acts (usvtrack keys says when each acts)");
  }
  if (with_claim) plan.claim = check_run_claim(Scenario(base), r.claim);

  const long budget = r.budget_runs;
  if (r.initial < -1) throw ConfigError("--initial = " + std::to_string(r.initial) + "; allowed: 0 or more runs");
  plan.initial = r.initial >= 0 ? r.initial : budget > 0 ? std::max(1L, budget / 4) : 16;
  if (budget > 0 && plan.initial > budget)
    throw ConfigError("--initial = " + std::to_string(plan.initial) + " is more than --budget-runs = " +
                      std::to_string(budget) + "; allowed: 0 to " + std::to_string(budget));
  plan.global = budget > 0 ? (budget - plan.initial) * 2 / 3 : 0;
  plan.local = budget > 0 ? budget - plan.initial - plan.global : 0;

  if (!r.map_keys.empty()) {
    if (r.map_keys.size() != 2 || r.map_keys[0] == r.map_keys[1])
      throw ConfigError("--map: expected two different searched keys KEY1,KEY2");
    std::size_t at[2];
    for (int m = 0; m < 2; ++m) {
      std::string names;
      bool found = false;
      for (std::size_t k = 0; k < space.dimensions(); ++k) {
        names += (names.empty() ? "" : ", ") + space.keys()[k].drawn.name;
        if (space.keys()[k].drawn.name == r.map_keys[m]) at[m] = k, found = true;
      }
      if (!found)
        throw ConfigError("--map: '" + printable(r.map_keys[m]) + "' is not a searched key; allowed: " + names);
    }
    if (r.map_points < 2 || r.map_points > 201)
      throw ConfigError("--map-points = " + std::to_string(r.map_points) + "; allowed: 2 to 201 per axis");
    plan.map = std::make_pair(at[0], at[1]);
  }
  return plan;
}

std::string falsify_config_text(const FalsifyPlan& plan, const std::vector<std::string>& values,
                                const std::string& comment) {
  std::map<std::string, std::string> keys;
  if (!plan.request.config.empty())
    for (const auto& [key, value] : parse_ini(plan.source->text(), plan.request.config).values) {
      const std::string section = key.substr(0, key.find('.'));
      if (section != claims_section && section != "ensemble") keys[key] = value;
    }
  std::vector<std::string> items = plan.request.overrides;
  std::vector<double> unit;
  // The point's overrides from its values (a 3-vector key with its other components at the base).
  const SearchSpace& space = *plan.space;
  for (std::size_t k = 0; k < space.dimensions(); ++k) {
    const SearchKey& key = space.keys()[k];
    const double x = number_of(values[k]);
    unit.push_back(key.high == key.low ? 0.0 : (x - key.low) / (key.high - key.low));
  }
  std::vector<std::string> point = space.overrides(unit);
  // Set exactly the values found (the unit coordinates may round): the texts are the evaluation's.
  for (std::size_t k = 0; k < space.dimensions(); ++k) {
    const DrawnKey& d = space.keys()[k].drawn;
    for (auto& o : point)
      if (o.substr(0, o.find('=')) == d.key) {
        if (d.component < 0) {
          o = d.key + "=" + values[k];
        } else {
          std::vector<std::string> c = csv_cells(o.substr(o.find('=') + 1));
          c[d.component] = values[k];
          o = d.key + "=" + c[0] + "," + c[1] + "," + c[2];
        }
      }
  }
  items.insert(items.end(), point.begin(), point.end());
  for (const auto& item : items) {
    const auto eq = item.find('=');
    keys[trim(item.substr(0, eq))] = trim(item.substr(eq + 1));
  }
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  std::string section;
  for (const auto& [key, value] : keys) {
    const std::string s = key.substr(0, key.find('.'));
    if (s != section) out << "\n[" << (section = s) << "]\n";
    out << key.substr(key.find('.') + 1) << " = " << value << "\n";
  }
  if (!plan.request.claim.formula.empty()) out << "\n[" << claims_section << "]\n" << claim_line(plan) << "\n";
  return out.str();
}

FalsifyResult run_falsify(const FalsifyPlan& plan, const std::string& out_dir) {
  const std::string dir = out_dir + "/";
  const std::shared_ptr<const FormulaClaimSpec> claim = std::make_shared<const FormulaClaimSpec>(plan.request.claim);
  const SearchObjective objective = [claim](const Scenario& scenario) {
    const ClaimRun run = run_claim(scenario, check_run_claim(scenario, *claim));
    return SearchOutcome{run.status, run.reason, run.robustness.value};
  };
  SearchRun searched = run_search(plan, out_dir, objective, "robustness");
  FalsifyResult result = std::move(searched.result);
  const FalsifyRequest& r = plan.request;
  const SearchSpace& space = *plan.space;
  const std::size_t n = result.evaluations.size();

  // The report.
  std::ostringstream brief;
  std::string point;
  if (result.best) {
    const FalsifyEvaluation& b = result.evaluations[*result.best];
    for (std::size_t k = 0; k < space.dimensions(); ++k)
      point += (k ? ", " : "") + space.keys()[k].drawn.name + " = " + b.values[k];
    if (result.violated)
      brief << "Violated: the claim " << r.claim.name << " fails at " << point << " (robustness "
            << number_text(b.robustness) << ", evaluation " << *result.best << " of " << n << "); reproduce: usvtrack "
            << "run --config " << dir << "counterexample.ini\n";
    else
      brief << "No violation found in " << n << " runs (" << std::round(result.seconds * 10) / 10
            << " s; budget " << budget_text(r) << "): a falsifier proves nothing by failing. The least robustness "
            << "found is " << number_text(b.robustness) << " at " << point << " (evaluation " << *result.best
            << ", its config: " << dir << "counterexample.ini).\n";
  } else {
    brief << "No run of the " << n << " completed: nothing to report but the failures in evaluations.csv.\n";
  }

  std::size_t failed = 0;
  std::map<std::string, std::pair<std::size_t, double>> phases;  // runs, best
  std::vector<std::string> order;
  for (const auto& e : result.evaluations) {
    failed += e.status != RunStatus::completed;
    auto [it, inserted] = phases.try_emplace(e.phase, 0, infinity);
    if (inserted) order.push_back(e.phase);
    ++it->second.first;
    if (e.status == RunStatus::completed) it->second.second = std::min(it->second.second, e.robustness);
  }
  std::ostringstream md;
  md << "# Falsification of " << r.claim.name << "\n\n" << brief.str() << "\n";
  md << "## Full report\n\n";
  md << "| | |\n|---|---|\n";
  md << "| claim | `" << claim_line(plan) << "` |\n";
  md << "| config | " << (r.config.empty() ? "(none: every key at its default)" : r.config) << " |\n";
  for (const auto& o : r.overrides) md << "| override | `" << o << "` |\n";
  for (const auto& k : space.keys())
    md << "| range | " << k.drawn.name << " in [" << format_real(k.low) << ", " << format_real(k.high) << "]"
       << (k.integer ? " (integers)" : "") << " |\n";
  md << "| budget | " << budget_text(r) << " |\n";
  md << "| evaluations | " << n << " (" << failed << " failed" << (result.replayed ? ", " + std::to_string(result.replayed) + " from the journal" : "") << ") |\n";
  md << "| time | " << std::round(result.seconds * 10) / 10 << " s |\n";
  md << "| stopped by | " << result.stopped_by << " |\n";
  md << "| methods | initial design " << design_name(plan.design) << " (seed " << r.seed << ", " << plan.initial
     << " runs), NLopt GN_DIRECT_L (global), LN_NELDERMEAD (local) |\n\n";
  md << "| phase | runs | least robustness |\n|---|---|---|\n";
  for (const auto& name : order)
    md << "| " << name << " | " << phases[name].first << " | " << number_text(phases[name].second) << " |\n";
  write_text(dir + "falsify.md", md.str());

  nlohmann::ordered_json j;
  j["claim"] = {{"name", r.claim.name}, {"formula", r.claim.formula}};
  j["violated"] = result.violated;
  j["evaluations"] = n;
  j["failed"] = failed;
  j["replayed"] = result.replayed;
  j["seconds"] = result.seconds;
  j["stopped_by"] = result.stopped_by;
  j["budget_runs"] = r.budget_runs;
  j["budget_seconds"] = r.budget_seconds;
  if (result.best) {
    const FalsifyEvaluation& b = result.evaluations[*result.best];
    j["best"]["evaluation"] = *result.best;
    j["best"]["phase"] = b.phase;
    if (std::isfinite(b.robustness)) j["best"]["robustness"] = b.robustness;
    else j["best"]["robustness"] = nullptr;
    for (std::size_t k = 0; k < space.dimensions(); ++k) j["best"]["values"][space.keys()[k].drawn.name] = b.values[k];
    j["best"]["config"] = "counterexample.ini";
  } else {
    j["best"] = nullptr;
  }
  result.brief = brief.str();
  j["summary"] = result.brief;
  write_text(dir + "falsify.json", j.dump(2) + "\n");

  if (result.best) {
    const FalsifyEvaluation& b = result.evaluations[*result.best];
    std::string comment = (result.violated ? "A counterexample of claim " : "The setting of least robustness of claim ") +
                          r.claim.name + " found by usvtrack falsify: robustness " + number_text(b.robustness) +
                          ".\nReproduce it: usvtrack run --config counterexample.ini --out DIR (or usvtrack verify, "
                          "which judges [claims]).";
    write_text(dir + "counterexample.ini", falsify_config_text(plan, b.values, comment));
  }
  if (plan.map)
    write_map(plan, searched.best_unit.empty() ? std::vector<double>(space.dimensions(), 0.5) : searched.best_unit, dir);
  return result;
}

}  // namespace usv
