#include "studies/study/study_runner.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "studies/scenario.hpp"
#include "studies/study/interrupt.hpp"
#include "studies/study/mpi_dispatch.hpp"
#include "studies/study/mpi_session.hpp"
#include "studies/study/run_dispatch.hpp"
#include "studies/study/study_journal.hpp"

namespace usv {

namespace {

void run_one(const ParameterValues& values, const StudyRunSpec& spec, const std::string& out_dir,
             StudyRunResult& result) {
  const auto start = std::chrono::steady_clock::now();
  result.controller = values.text("controller.name");
  try {
    const Scenario scenario(values);
    std::string dir;
    if (!spec.subdir.empty()) {
      dir = (std::filesystem::path(out_dir) / spec.subdir).string();
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw ConfigError("cannot create '" + dir + "': " + ec.message());
    }
    const RunRecord record = execute_run(scenario, dir);
    result.status = record.status;
    result.reason = record.failure_reason;
    result.metrics = record.metrics;
    result.t_final = record.simulation.t_final;
    result.steps = record.simulation.stats.steps;
    result.rhs_evals = record.simulation.stats.rhs_evals;
  } catch (const std::exception& e) {
    result.status = "failed";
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

// The journal of the study in out_dir: a new one, or with resume the one there (checked to be
// this study's), whose runs are copied into results.
std::optional<JournalWriter> open_journal(const std::string& out_dir, const JournalHeader& header, bool resume,
                                          const std::vector<StudyRunSpec>& runs,
                                          std::vector<StudyRunResult>& results) {
  if (out_dir.empty() || !MpiSession::is_root()) return std::nullopt;  // in an MPI job, rank 0 journals
  const std::string path = journal_path(out_dir);
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) {
    JournalContents journal = read_journal(path);
    if (journal.has_header) {  // else it was cut before its header: no run finished
      check_same_study(journal.header, header, path);
      for (auto& [i, result] : journal.finished) {
        if (journal.labels[i] != runs[i].label)
          throw JournalMismatch("--resume: " + path + " records run " + std::to_string(i) + " as '" +
                                journal.labels[i] + "', this study calls it '" + runs[i].label + "'");
        results[i] = std::move(result);
      }
      return JournalWriter::resume(path, journal.valid_bytes);
    }
  }
  return JournalWriter::create(path, header);
}

}  // namespace

std::size_t count_failed(const std::vector<StudyRunResult>& results) {
  std::size_t n = 0;
  for (const auto& r : results) n += r.status != "completed";
  return n;
}

std::vector<StudyRunResult> execute_study(const std::string& config_path, const std::vector<std::string>& base_overrides,
                                          const std::vector<StudyRunSpec>& runs, const std::string& out_dir,
                                          const StudyOptions& options) {
  // Every run's values are resolved here, so that a bad value stops the study before anything
  // runs, but only their fingerprint is kept: a run resolves its values again when it starts.
  const ScenarioSource source(config_path);
  auto run_overrides = [&](const StudyRunSpec& spec) {
    std::vector<std::string> overrides = base_overrides;
    overrides.insert(overrides.end(), spec.overrides.begin(), spec.overrides.end());
    return overrides;
  };
  auto resolve_run = [&](const StudyRunSpec& spec) {
    try {
      return source.resolve(run_overrides(spec));
    } catch (const ConfigError& e) {
      throw ConfigError("run '" + spec.label + "': " + e.what());
    }
  };
  const std::string kind = options.kind.empty() ? options.label : options.kind;
  StudyFingerprint fingerprint(kind);
  for (const auto& spec : runs) {
    const ParameterValues values = resolve_run(spec);
    fingerprint.add_run(spec, &values);
  }

  std::vector<StudyRunResult> results(runs.size());
  std::optional<JournalWriter> journal =
      open_journal(out_dir, {kind, runs.size(), fingerprint.finish()}, options.resume, runs, results);
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (results[i].status != "not run") continue;  // journaled by an earlier session
    pending.push_back(i);
    // A run that was in flight when that session died may have left a partial folder.
    if (options.resume && !out_dir.empty() && !runs[i].subdir.empty())
      std::filesystem::remove_all(std::filesystem::path(out_dir) / runs[i].subdir);
  }
  if (options.resume && !options.progress.quiet && pending.size() < runs.size())
    std::cerr << options.label << ": resuming: " << runs.size() - pending.size() << " of " << runs.size()
              << " runs are in " << journal_path(out_dir) << ", " << pending.size() << " to run\n";
  ProgressLine progress(options.label, pending.size(), progress_enabled(options.progress, pending.size()), std::cerr,
                        stderr_is_terminal());
  dispatch_study(
      {config_path, base_overrides, runs, out_dir, options}, pending,
      [&](std::size_t i) {
        StudyRunResult result;
        if (interrupt_requested()) return result;  // "not run": the study is stopping
        ParameterValues values;
        try {
          values = resolve_run(runs[i]);
        } catch (const std::exception& e) {  // resolved once already; reported, never thrown from a worker
          result.status = "failed";
          result.reason = e.what();
          return result;
        }
        run_one(values, runs[i], out_dir, result);
        return result;
      },
      [&](std::size_t i, StudyRunResult&& result) {
        if (result.status == "not run") return;
        // Journaled before it counts as done, on the process that writes the outputs.
        if (journal) journal->append_run(i, runs[i].label, result);
        results[i] = std::move(result);
        progress.run_finished(results[i].status != "completed");
      });
  progress.finish();
  if (!MpiSession::is_root()) return results;  // another rank of an MPI job: rank 0 holds them
  std::size_t done = 0;
  for (const auto& r : results) done += r.status != "not run";
  if (done < results.size()) throw StudyInterrupted(interrupt_signal(), out_dir, done, results.size());
  return results;
}

}  // namespace usv
