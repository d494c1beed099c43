#include "usvtrack/studies/claims/cross_run.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

namespace usv {

namespace fs = std::filesystem;

RunSummary read_run_summary(const std::string& path, const std::string& folder) {
  const JsonValue doc = read_json_file(path);
  if (!doc.is_object()) throw ConfigError(path + ": expected a JSON object (a run's summary.json)");
  RunSummary r;
  r.folder = folder;
  auto text = [&](const JsonValue* v) { return v && v->kind() == JsonValue::Kind::string ? v->string() : std::string(); };
  r.controller = text(doc.find("controller"));
  const auto status = run_status_named(text(doc.find("status")));
  if (!status)
    throw ConfigError(printable(path, 400) + ": 'status' is not one of: completed, failed, interrupted, not run");
  r.status = *status;
  if (const JsonValue* sc = doc.find("scenario")) r.initial_eta = text(sc->find("initial.eta"));
  const JsonValue* m = doc.find("metrics");
  if (!m || !m->is_object()) throw ConfigError(path + ": no 'metrics' object (is this a run's summary.json?)");
  r.duration = m->optional_number("duration").value_or(0.0);
  r.convergence_time_overall = m->optional_number("convergence_time_overall");
  if (const JsonValue* w = m->find("converged_within_T"); w && w->kind() == JsonValue::Kind::boolean)
    r.converged_within_T = w->boolean();
  r.predefined_time = m->optional_number("predefined_time");
  if (const JsonValue* p = doc.find("controller_parameters")) {
    r.settling_time = p->optional_number("settling_time");
    if (!r.predefined_time) r.predefined_time = p->optional_number("predefined_time");
  }
  return r;
}

std::vector<RunSummary> read_run_summaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ConfigError("--sweep '" + printable(dir, 400) + "': not a folder");
  std::vector<std::pair<std::string, fs::path>> found;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    // A hidden folder (the previous output a --force set aside, .replaced-PID) holds no run of this sweep.
    if (it->is_directory() && it->path().filename().string().rfind('.', 0) == 0) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->path().filename() != "summary.json") continue;
    const fs::path folder = fs::relative(it->path().parent_path(), dir);
    if (folder.empty() || folder == ".") continue;  // the folder's own summary is not a run
    found.emplace_back(folder.string(), it->path());
  }
  if (found.empty())
    throw ConfigError("--sweep '" + printable(dir, 400) + "': no run sub-folder with a summary.json (allowed: a folder of runs, as "
                      "written by usvtrack run or usvtrack sweep)");
  std::sort(found.begin(), found.end());
  std::vector<RunSummary> runs;
  for (const auto& [folder, path] : found) runs.push_back(read_run_summary(path.string(), folder));
  return runs;
}

ClaimResult evaluate_predefined_time_property(const std::vector<RunSummary>& runs) {
  ClaimResult c;
  c.name = "sweep.predefined_time";
  c.statement = "every run's tracking errors settle before its predefined time T, whatever the initial state";
  c.equations = "Theorem 2, (27), (41)";
  c.inequality = "t_s <= T in every run that has a predefined time T (t_s: the settling time, censored when the "
                 "error does not stay in its band for the hold time)";
  c.margin_unit = std::string("s");
  double worst_margin = std::numeric_limits<double>::infinity(), latest = 0.0;
  int with_T = 0, converged = 0, violated = 0, unreached = 0;
  std::string worst_run, failing;
  double worst_T = 0.0, largest_ratio = 0.0;
  for (const auto& r : runs) {
    if (!r.predefined_time) continue;
    ++with_T;
    const double T = *r.predefined_time;
    if (!r.convergence_time_overall) {
      // Censored: a run that was inside its bands from T on but too short for the hold time cannot
      // tell (converged_within_T empty), one that was outside after T did not settle within T.
      if (!r.converged_within_T) {
        ++unreached;
      } else {
        ++violated;
        failing += (failing.empty() ? "" : ", ") + r.folder + " (not converged)";
      }
      continue;
    }
    ++converged;
    const double t = *r.convergence_time_overall;
    latest = std::max(latest, t);
    largest_ratio = std::max(largest_ratio, t / T);
    if (T - t < worst_margin) {
      worst_margin = T - t;
      worst_run = r.folder;
      worst_T = T;
      c.time = t;
    }
    if (t > T) {
      ++violated;
      failing += (failing.empty() ? "" : ", ") + r.folder + " (" + format_real(t) + " s > T = " + format_real(T) + " s)";
    }
  }
  c.measured = {{"runs", double(runs.size())}, {"runs_with_T", double(with_T)}, {"runs_converged", double(converged)},
                {"latest_convergence_time", latest}, {"largest_convergence_time_over_T", largest_ratio}};
  if (converged > 0) c.bound = {{"T_of_tightest_run", worst_T}};
  c.margin = worst_margin;
  c.tolerance = "convergence = |eta_e,i| < the runs' convergence tolerance, to stay";
  if (with_T == 0) {
    c.verdict = Verdict::not_applicable;
    c.note = "no run reports a predefined time T";
  } else if (violated > 0) {
    c.verdict = Verdict::violated;
    c.note = "failing: " + failing;
  } else if (unreached > 0) {
    c.verdict = Verdict::not_reached;
    c.note = std::to_string(unreached) + " run(s) cannot tell: they ended before T, or inside their bands from T on "
             "for less than the settling hold";
  } else {
    c.verdict = Verdict::holds_within_tolerance;
    c.note = "tightest run: " + worst_run;
  }
  if (with_T < int(runs.size())) c.note += "; " + std::to_string(runs.size() - with_T) + " run(s) without T skipped";
  return c;
}

}  // namespace usv
