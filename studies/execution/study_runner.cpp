#include "usvtrack/studies/execution/study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"
#include "usvtrack/studies/execution/mpi_dispatch.hpp"
#include "usvtrack/studies/execution/mpi_session.hpp"
#include "usvtrack/studies/execution/run_dispatch.hpp"
#include "usvtrack/studies/execution/study_plan.hpp"
#include "usvtrack/studies/execution/user_exit.hpp"
#include "usvtrack/studies/execution/study_fingerprint.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/storage/output_record.hpp"

namespace usv {

unsigned study_jobs(int requested, const std::string& what) {
  if (requested < 0 || requested > 4096)
    throw ConfigError(what + " " + std::to_string(requested) + ": allowed 0 (every core) to 4096");
  return static_cast<unsigned>(requested);
}

namespace {

void run_one(const ParameterValues& values, const StudyRunSpec& spec, const std::string& out_dir,
             StudyRunResult& result) {
  const auto start = std::chrono::steady_clock::now();
  result.controller = values.text("controller.name");
  std::string dir;
  if (!spec.subdir.empty()) dir = (std::filesystem::path(out_dir) / spec.subdir).string();
  const RunInProgress in_progress(dir, spec.label);  // for the report of a process user code ends
  try {
    const Scenario scenario(values);
    if (!dir.empty()) make_output_subfolder(out_dir, spec.subdir);  // refused once the process is ending
    const RunRecord record = execute_run(scenario, dir);
    result.status = record.status;
    result.reason = record.failure_reason;
    result.metrics = record.metrics;
    result.t_final = record.simulation.t_final;
    result.steps = record.simulation.stats.steps;
    result.rhs_evals = record.simulation.stats.rhs_evals;
  } catch (const IoError& e) {
    // The system failed this run's files: not a result of the run, so not journaled.
    result.status = RunStatus::not_written;
    result.reason = e.what();
  } catch (const std::exception& e) {
    result.status = RunStatus::failed;
    result.reason = e.what();
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_same_study(const JournalHeader& recorded, const JournalHeader& now, const std::string& path) {
  if (recorded.kind == now.kind && recorded.runs == now.runs && recorded.fingerprint == now.fingerprint) return;
  std::string what = "a " + recorded.kind + " of " + std::to_string(recorded.runs) + " runs";
  if (recorded.kind == now.kind && recorded.runs == now.runs)
    what += " with other values (config file contents, --controller, --set or grid values differ)";
  else
    what += ", this is a " + now.kind + " of " + std::to_string(now.runs) + " runs";
  throw JournalMismatch("--resume: " + path + " records a different study (" + what +
                        "); resume with the command that started it, or start this study with --force or "
                        "into another --out");
}

// A journaled run is kept only while its folder holds what the run wrote (the folder's record
// says what, with digests): a folder deleted or a summary.json changed since puts it back among
// the runs to do. Returns the problems found, one line per run.
std::vector<std::string> drop_runs_whose_folders_changed(const std::string& out_dir, const StudyRuns& runs,
                                                         std::map<std::size_t, StudyRunResult>& journaled) {
  std::vector<std::string> problems;
  for (auto it = journaled.begin(); it != journaled.end();) {
    const StudyRunSpec spec = runs.at(it->first);
    if (spec.subdir.empty()) {
      ++it;
      continue;
    }
    const std::vector<std::string> required =
        it->second.status == RunStatus::completed ? std::vector<std::string>{"summary.json"} : std::vector<std::string>{};
    const std::vector<std::string> found =
        check_recorded_folder(std::filesystem::path(out_dir) / spec.subdir, required);
    if (found.empty()) {
      ++it;
      continue;
    }
    std::string line = "run " + std::to_string(it->first) + " (" + printable(spec.subdir, 200) + "): ";
    for (std::size_t k = 0; k < found.size(); ++k) line += (k ? "; " : "") + found[k];
    problems.push_back(line);
    it = journaled.erase(it);
  }
  return problems;
}

// The journal of the study in out_dir: a new one, or with resume the one there (checked to be
// this study's), whose runs are copied into `journaled` while their folders still hold what
// they wrote (the others are written out of the journal and run again).
std::optional<JournalWriter> open_journal(const std::string& out_dir, const JournalHeader& header, bool resume,
                                          const StudyRuns& runs, std::map<std::size_t, StudyRunResult>& journaled,
                                          bool quiet) {
  if (out_dir.empty()) return std::nullopt;
  const std::string path = journal_path(out_dir);
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) {
    JournalContents journal = read_journal(path);
    if (journal.has_header) {  // else it was cut before its header: no run finished
      check_same_study(journal.header, header, path);
      for (auto& [i, result] : journal.finished) {
        const std::string label = runs.at(i).label;
        if (journal.labels[i] != label)
          throw JournalMismatch("--resume: " + path + " records run " + std::to_string(i) + " as '" +
                                journal.labels[i] + "', this study calls it '" + printable(label) + "'");
        journaled.emplace(i, std::move(result));
      }
      const std::vector<std::string> changed = drop_runs_whose_folders_changed(out_dir, runs, journaled);
      if (changed.empty()) return JournalWriter::resume(path, journal.valid_bytes);
      (void)quiet;  // said whatever the progress setting: results the journal held are being redone
      std::cerr << "usvtrack: resuming: " << changed.size() << " journaled run" << (changed.size() > 1 ? "s run" : " runs")
                << " again, as " << (changed.size() > 1 ? "their folders no" : "its folder no")
                << " longer hold what was written:\n";
      const std::size_t shown = std::min<std::size_t>(changed.size(), 10);
      for (std::size_t k = 0; k < shown; ++k) std::cerr << "  " << changed[k] << "\n";
      if (changed.size() > shown) std::cerr << "  and " << changed.size() - shown << " more\n";
      return JournalWriter::rewrite(path, header, journaled, journal.labels);
    }
  }
  return JournalWriter::create(path, header);
}

std::string system_failure_message(std::size_t index, const StudyRunSpec& spec, const std::string& reason,
                                   const std::string& out_dir, bool folder_gone) {
  std::string text = "run " + std::to_string(index) + " ('" + printable(spec.label) + "') could not be written: " + reason +
                     "; the study stopped";
  if (folder_gone) return text + " (its folder is gone, and with it the journal)";
  if (replacing_output_dir(out_dir))
    return text + " before its first run was journaled, so the previous output of '" + printable(out_dir, 400) +
           "' is put back";
  return text + "; the runs that finished are in " + journal_path(out_dir) +
         ": once the system is fixed (space freed, the folder writable), the same command with --resume runs the others";
}

}  // namespace

std::size_t count_failed(const std::vector<StudyRunResult>& results) {
  std::size_t n = 0;
  for (const auto& r : results) n += r.status != RunStatus::completed;
  return n;
}

namespace {

// A run's values from the plan: the config, the study's overrides, the run's own.
class RunResolver {
 public:
  explicit RunResolver(const StudyPlan& plan)
      : plan_(plan), base_(plan.override_items()), origins_(plan.override_origins()) {}

  ParameterValues operator()(const StudyRunSpec& spec) const {
    std::vector<std::string> overrides = base_;
    overrides.insert(overrides.end(), spec.overrides.begin(), spec.overrides.end());
    std::vector<IntegerSetting> integers;
    for (const auto& [key, value] : spec.integers)
      integers.push_back({key, value, plan_.options.axis_origin + " " + key});
    try {
      return plan_.config->resolve(overrides, origins_, integers);
    } catch (const ConfigError& e) {
      throw ConfigError("run '" + printable(spec.label) + "': " + e.what());
    }
  }
  ParameterValues base() const { return plan_.config->resolve(base_, origins_); }

 private:
  const StudyPlan& plan_;
  std::vector<std::string> base_;
  OverrideOrigins origins_;
};

std::string plan_kind(const StudyPlan& plan) {
  if (!plan.kind.empty()) return plan.kind;
  return plan.options.kind.empty() ? plan.options.label : plan.options.kind;
}

// The study is checked and identified before anything runs, in a time that does not grow with the
// number of runs of a grid: a listed study (compare, reproduce: a few runs) resolves every run; a
// grid study resolves the representative points of its grid (each axis's values in turn with the
// other axes at their first value, a range by its two ends), so that a bad value, a key that acts
// on no run or an output too large stops it at once. A run resolves its values again when it
// starts. check_interrupt is called before each resolution (a signal stops the study there too).
std::string check_plan(const StudyPlan& plan, const RunResolver& resolve_run, const std::function<void()>& check_interrupt) {
  const ScenarioSource& source = *plan.config;
  const StudyRuns& runs = plan.runs;
  const StudyOptions& options = plan.options;
  StudyFingerprint fingerprint(plan_kind(plan));
  // --set and the grid's keys must act on some run of the study; a listed run's own keys on it.
  OverrideUse study_keys;
  for (const auto& o : plan.overrides)
    if (!o.implied && o.key != "controller.name") study_keys.add(o.item(), o.option);
  OutputEstimate per_run, listed_runs;  // per_run: the largest of a grid's representative runs
  std::optional<ParameterValues> any_values;
  const auto examine = [&](const StudyRunSpec& spec, bool listed) {
    check_interrupt();
    const ParameterValues values = resolve_run(spec);
    if (listed) {
      fingerprint.add_run(spec, &values);
      OverrideUse own;
      for (const auto& item : spec.overrides) own.add(item, "run '" + printable(spec.label) + "', override");
      own.record(source.schema(), values);
      own.refuse_unused();
      listed_runs.add(estimated_run_output(values));
    } else {
      for (const auto& item : spec.overrides) study_keys.add(item, options.axis_origin);
      for (const auto& [key, value] : spec.integers) study_keys.add(key + "=" + std::to_string(value), options.axis_origin);
      const OutputEstimate e = estimated_run_output(values);
      if (e.total() > per_run.total()) per_run = e;
    }
    study_keys.record(source.schema(), values);
    if (!any_values) any_values = values;
  };
  if (!runs.is_grid()) {
    for (std::size_t i = 0; i < runs.size(); ++i) examine(runs.at(i), true);
  } else {
    fingerprint.add_grid(resolve_run.base(), runs.axes());
    std::size_t stride = runs.size();
    for (const auto& axis : runs.axes()) {
      stride /= axis.size();
      for (const auto& piece : axis.pieces()) {
        examine(runs.at(piece.start * stride), false);
        if (piece.range && piece.last > piece.first)
          examine(runs.at((piece.start + static_cast<std::size_t>(piece.last - piece.first)) * stride), false);
      }
    }
    if (runs.axes().empty() && runs.size() > 0) examine(runs.at(0), false);
  }
  study_keys.refuse_unused();
  // Each run's folder, and its rows of runs.csv, timings.csv, study.json and the journal.
  constexpr double table_bytes_per_run = 6e3;
  OutputEstimate study = listed_runs;
  if (runs.is_grid()) study.add(per_run, static_cast<double>(runs.size()));
  study.tables = table_bytes_per_run * static_cast<double>(runs.size());
  if (any_values) check_output_size(*any_values, study, "the study of " + std::to_string(runs.size()) + " runs");
  return fingerprint.finish();
}

}  // namespace

std::string check_study(const StudyPlan& plan) {
  return check_plan(plan, RunResolver(plan), [] {});
}

StudyTally execute_study(const StudyPlan& plan, const StudyRowSink& rows) {
  const StudyRuns& runs = plan.runs;
  const std::string& out_dir = plan.out_dir;
  const StudyOptions& options = plan.options;
  const RunResolver resolve_run(plan);
  const std::string kind = plan_kind(plan);
  const bool root = MpiSession::is_root();  // in an MPI job, rank 0 checks, journals and reports

  // Finished runs not yet handed to `rows`, by index: the journaled ones of a resumed study, and
  // runs that finished before an earlier one.
  std::map<std::size_t, StudyRunResult> waiting;
  // Other ranks of an MPI job leave the checks to rank 0. A signal here stops the study too.
  const auto check_interrupt = [&] {
    if (interrupt_requested()) throw StudyInterrupted(interrupt_signal(), out_dir, 0, runs.size());
  };
  const auto prepare = [&] { return check_plan(plan, resolve_run, check_interrupt); };
  // The fingerprint (which throws on a bad run) is made before the header: GCC 12 destroys the
  // members of a braced temporary twice when a later initializer throws (ASan: stack-use-after-scope).
  const std::string fingerprint = root ? prepare() : std::string();
  const JournalHeader header{kind, runs.size(), fingerprint};
  std::optional<JournalWriter> journal =
      root ? open_journal(out_dir, header, options.resume, runs, waiting, options.progress.quiet) : std::nullopt;
  if (!root) adopt_output_dir(out_dir);  // an MPI rank records the files of the run folders it writes
  std::optional<StudyInProgress> in_progress;  // for the report of a process user code ends
  if (journal) in_progress.emplace(journal_path(out_dir));

  PendingRuns pending = PendingRuns::all(runs.size());
  if (options.resume && root) {
    std::vector<std::size_t> listed;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (!waiting.count(i)) listed.push_back(i);  // not journaled by an earlier command
    // A run that was in flight when that command died may have left a partial folder. A grid's
    // folders are found by listing runs/ (not by asking for each of its runs).
    if (!out_dir.empty()) {
      namespace fs = std::filesystem;
      std::error_code ec;
      if (runs.is_grid()) {
        const fs::path folder = fs::path(out_dir) / "runs";
        std::vector<fs::path> stale;
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
          const std::string name = entry.path().filename().string();
          std::size_t index = 0;
          const auto r = std::from_chars(name.data(), name.data() + name.size(), index);
          if (r.ec == std::errc() && r.ptr == name.data() + name.size() && !waiting.count(index)) stale.push_back(entry.path());
        }
        for (const auto& path : stale) fs::remove_all(path, ec);
      } else {
        for (const std::size_t i : listed) {
          const StudyRunSpec spec = runs.at(i);
          if (!spec.subdir.empty()) fs::remove_all(fs::path(out_dir) / spec.subdir, ec);
        }
      }
    }
    pending = PendingRuns::listed(std::move(listed));
  }
  if (options.resume && !options.progress.quiet && pending.size() < runs.size())
    std::cerr << options.label << ": resuming: " << runs.size() - pending.size() << " of " << runs.size()
              << " runs are in " << journal_path(out_dir) << ", " << pending.size() << " to run\n";

  StudyTally tally;
  tally.runs = runs.size();
  std::size_t next_row = 0;  // the first run not yet handed to `rows`
  std::atomic<bool> stopping{false};  // `rows` or the system failed: no new run starts
  bool replacement_committed = false;
  auto flush_rows = [&] {
    for (auto it = waiting.begin(); it != waiting.end() && it->first == next_row; it = waiting.erase(it), ++next_row) {
      tally.failed += it->second.status != RunStatus::completed;
      if (!rows || stopping.load()) continue;
      try {
        rows(next_row, runs.at(next_row), it->second);
      } catch (...) {
        stopping.store(true);
        throw;  // the dispatcher stops handing out runs and rethrows it once the runs in flight are done
      }
    }
  };
  if (root) flush_rows();

  ProgressLine progress(options.label, pending.size(), progress_enabled(options.progress, pending.size()), std::cerr,
                        stderr_is_terminal());
  dispatch_study(
      plan, pending,
      [&](std::size_t i) {
        StudyRunResult result;
        // "not run": the study is stopping, or user code is ending the process (user_exit.hpp)
        if (interrupt_requested() || stopping.load() || user_code_is_ending_process()) return result;
        if (!out_dir.empty()) {
          result.reason = output_dir_gone(out_dir);
          if (!result.reason.empty()) {
            result.status = RunStatus::not_written;
            return result;
          }
        }
        const StudyRunSpec spec = runs.at(i);
        ParameterValues values;
        try {
          values = resolve_run(spec);
        } catch (const std::exception& e) {  // resolved once already; reported, never thrown from a worker
          result.status = RunStatus::failed;
          result.reason = e.what();
          return result;
        }
        run_one(values, spec, out_dir, result);
        return result;
      },
      [&](std::size_t i, StudyRunResult&& result) {
        if (result.status == RunStatus::not_run) return;
        const std::string gone = out_dir.empty() ? std::string() : output_dir_gone(out_dir);
        if (result.status == RunStatus::not_written || !gone.empty()) {
          // The system failed the study (a full disk, its folder gone): no new run starts, and the
          // run is left to --resume, which runs what the journal lacks.
          stopping.store(true);
          throw IoError(system_failure_message(i, runs.at(i), gone.empty() ? result.reason : gone, out_dir, !gone.empty()));
        }
        // Journaled before it counts as done, on the process that writes the outputs.
        if (journal) {
          journal->append_run(i, runs.at(i).label, result);
          // From its first journaled run the folder holds a study to resume: a replaced output stays replaced.
          if (!replacement_committed) commit_output_dir_holding(out_dir);
          replacement_committed = true;
        }
        progress.run_finished(result.status != RunStatus::completed);
        waiting.emplace(i, std::move(result));
        flush_rows();
      });
  progress.finish();
  if (!root) return tally;  // another rank of an MPI job: rank 0 holds the results
  const std::size_t done = next_row + waiting.size();
  if (done < runs.size()) throw StudyInterrupted(interrupt_signal(), out_dir, done, runs.size());
  note_study_runs_done();
  return tally;
}

StudyRowSink collect_into(StudyOutcome& outcome) {
  return [&outcome](std::size_t, const StudyRunSpec& spec, const StudyRunResult& result) {
    outcome.runs.push_back(spec);
    outcome.results.push_back(result);
  };
}

StudyTally execute_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                         const StudyRuns& runs, const std::string& out_dir, const StudyOptions& options,
                         const StudyRowSink& rows) {
  StudyPlan plan = listed_study_plan(std::make_shared<const ScenarioSource>(config_path), base_overrides, {}, out_dir,
                                     options);
  plan.runs = runs;
  return execute_study(plan, rows);
}

StudyOutcome collect_study(const StudyPlan& plan) {
  StudyOutcome outcome;
  outcome.runs.reserve(plan.runs.size());
  outcome.results.reserve(plan.runs.size());
  execute_study(plan, collect_into(outcome));
  return outcome;
}

StudyOutcome collect_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                           std::vector<StudyRunSpec> runs, const std::string& out_dir, const StudyOptions& options) {
  return collect_study(listed_study_plan(std::make_shared<const ScenarioSource>(config_path), base_overrides,
                                         std::move(runs), out_dir, options));
}

}  // namespace usv
