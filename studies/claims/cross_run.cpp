#include "usvtrack/studies/claims/cross_run.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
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
  r.reason = text(doc.find("failure_reason"));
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

std::vector<RunSummary> read_run_summaries(const FinishedFolder& folder) {
  const std::string where = "--sweep '" + printable(folder.path, 400) + "'";
  if (folder.kind == FinishedKind::run)
    throw ConfigError(where + ": the folder of one run; allowed: a folder of runs, as written by usvtrack sweep, or "
                      "runs made one by one in the folders below one folder");
  if (folder.runs.empty())
    throw ConfigError(where + ": no run sub-folder with a summary.json (allowed: a folder of runs, as written by "
                      "usvtrack run or usvtrack sweep)");
  std::vector<RunSummary> runs;
  for (const auto& run : folder.runs) {
    if (run.has_summary) {
      runs.push_back(read_run_summary((fs::path(folder.path) / run.folder / "summary.json").string(), run.folder));
      continue;
    }
    // Failed before it wrote anything (its folder could not be made, its scenario not built).
    RunSummary r;
    r.folder = run.folder;
    r.controller = run.controller;
    r.status = run_status_named(run.status).value_or(RunStatus::failed);
    r.has_summary = false;
    r.reason = run.reason;
    runs.push_back(r);
  }
  return runs;
}

std::vector<RunSummary> read_run_summaries(const std::string& dir) {
  StudyFolderWords words;
  words.folder = "--sweep";
  return read_run_summaries(open_finished_folder(dir, words));
}

ClaimResult evaluate_predefined_time_property(const std::vector<RunSummary>& runs) {
  ClaimResult c;
  c.name = "sweep.predefined_time";
  c.statement = "every run's tracking errors settle before its predefined time T, whatever the initial state";
  c.equations = "Theorem 2, (27), (41)";
  c.inequality = "t_s <= T in every run that has a predefined time T (t_s: the settling time, censored when the "
                 "error does not stay in its band for the hold time)";
  c.margin_unit = std::string("s");
  double tightest = std::numeric_limits<double>::infinity(), latest = 0.0;
  int with_T = 0, settled = 0, late = 0, unsettled = 0, undecided = 0, without_T = 0;
  std::string tightest_run, failing, cannot_tell;
  double tightest_T = 0.0, largest_ratio = 0.0;
  std::optional<double> tightest_time;
  const auto add = [](std::string& list, const std::string& item) { list += (list.empty() ? "" : ", ") + item; };
  for (const auto& r : runs) {
    if (!r.has_summary) {
      // Whether it had a T is not known either: it cannot tell, and the claim is not decided.
      ++undecided;
      add(cannot_tell, r.folder + " (failed before writing its summary: " + r.reason + ")");
      continue;
    }
    if (!r.predefined_time) {
      ++without_T;
      continue;
    }
    ++with_T;
    const double T = *r.predefined_time;
    if (!r.convergence_time_overall) {
      // Censored: a run that was inside its bands from T on but too short for the hold time cannot
      // tell (converged_within_T empty); one that was outside after T did not settle within T, by
      // an amount the run does not show.
      if (!r.converged_within_T) {
        ++undecided;
        add(cannot_tell, r.folder);
      } else {
        ++unsettled;
        add(failing, r.folder + " (did not settle: outside its band after T = " + format_real(T) + " s)");
      }
      continue;
    }
    ++settled;
    const double t = *r.convergence_time_overall;
    latest = std::max(latest, t);
    largest_ratio = std::max(largest_ratio, t / T);
    if (T - t < tightest) {
      tightest = T - t;
      tightest_run = r.folder;
      tightest_T = T;
      tightest_time = t;
    }
    if (t > T) {
      ++late;
      add(failing, r.folder + " (" + format_real(t) + " s > T = " + format_real(T) + " s)");
    }
  }
  c.measured = {{"runs", double(runs.size())},          {"runs_with_T", double(with_T)},
                {"runs_converged", double(settled)},      {"runs_not_settled", double(unsettled)},
                {"runs_that_cannot_tell", double(undecided)}, {"latest_convergence_time", latest},
                {"largest_convergence_time_over_T", largest_ratio}};
  if (settled > 0) c.bound = {{"T_of_tightest_run", tightest_T}};
  c.tolerance = "convergence = |eta_e,i| < the runs' convergence tolerance, to stay";
  // The claim's margin is known only when every run with a T settled: a run that did not has no t_s.
  const bool margin_known = settled > 0 && unsettled == 0 && undecided == 0;
  if (margin_known) {
    c.margin = tightest;
    c.time = tightest_time;
  }
  const std::string tightest_note =
      settled > 0 ? "tightest settled run: " + tightest_run + " (T - t_s = " + format_real(tightest) + " s)" : "";
  if (with_T == 0 && undecided == 0) {
    c.verdict = Verdict::not_applicable;
    c.note = "no run reports a predefined time T";
  } else if (late + unsettled > 0) {
    c.verdict = Verdict::violated;
    c.note = "failing: " + failing;
    if (!margin_known)
      c.note += "; the margin is not known: " +
                std::string(unsettled > 0 ? "a run that did not settle exceeds its T by an amount the run does not show"
                                          : "some runs cannot tell") +
                (tightest_note.empty() ? "" : "; " + tightest_note);
  } else if (undecided > 0) {
    c.verdict = Verdict::not_reached;
    c.note = std::to_string(undecided) + " run(s) cannot tell: " + cannot_tell +
             " (a run that ended before T, or was inside its bands from T on for less than the settling hold, or "
             "failed); the margin is not known" + (tightest_note.empty() ? "" : "; " + tightest_note);
  } else {
    c.verdict = Verdict::holds_within_tolerance;
    c.note = "tightest run: " + tightest_run;
  }
  if (undecided > 0 && c.verdict == Verdict::violated) c.note += "; cannot tell: " + cannot_tell;
  if (without_T > 0) c.note += "; " + std::to_string(without_T) + " run(s) without T skipped";
  return c;
}

}  // namespace usv
