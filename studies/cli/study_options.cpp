#include "usvtrack/studies/cli/study_options.hpp"

#include <csignal>
#include <iostream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"
#include "usvtrack/studies/reports/figures.hpp"
#include "usvtrack/studies/storage/journal.hpp"
#include "usvtrack/studies/storage/study_folder.hpp"
#include "usvtrack/studies/execution/interrupt.hpp"

namespace po = boost::program_options;

namespace usv {

namespace {

// Whether a switch (--quiet, --force, ...) was given; the switches are bool_switch values.
bool switched(const po::variables_map& vm, const char* name) {
  if (!vm.count(name)) return false;
  const bool* on = boost::any_cast<bool>(&vm[name].value());
  return !on || *on;
}

bool resuming(const po::variables_map& vm) { return switched(vm, "resume"); }

}  // namespace

void add_study_options(po::options_description& desc) {
  desc.add_options()("jobs,j", po::value<int>()->default_value(0),
                     "runs executed at once (0: every core); results do not depend on it")(
      "progress", po::bool_switch(), "show the progress line even when stderr is not a terminal")(
      "quiet,q", po::bool_switch(), "no progress line")(
      "force", po::bool_switch(), "write into an existing, non-empty output directory")(
      "resume", po::bool_switch(), "continue the interrupted study in --out: run only the runs its journal does not record");
}

StudyOptions study_options_from(const po::variables_map& vm, const std::string& label) {
  StudyOptions options;
  options.jobs = study_jobs(vm["jobs"].as<int>(), "--jobs");
  if (switched(vm, "quiet") && switched(vm, "progress"))
    throw ConfigError("--quiet and --progress exclude each other; allowed: one of them, or neither");
  options.progress.quiet = switched(vm, "quiet");
  options.progress.forced = switched(vm, "progress");
  options.label = label;
  options.resume = resuming(vm);
  return options;
}

void prepare_study_output(const po::variables_map& vm, const std::string& out_dir, bool nested_studies) {
  const bool force = switched(vm, "force");
  if (resuming(vm) && force)
    throw ConfigError("--resume and --force exclude each other: --resume continues the study in --out, --force "
                      "starts it afresh");
  prepare_study_folder(out_dir,
                       resuming(vm) ? StudyFolderMode::resume : force ? StudyFolderMode::replace : StudyFolderMode::fresh,
                       nested_studies);
}

int report_interruption(const StudyInterrupted& interruption, const std::string& out_dir, bool nested_studies, int argc,
                        char** argv) {
  const char* name = signal_name(interruption.signal == 0 ? SIGINT : interruption.signal);
  const int status = interrupt_exit_status(interruption.signal == 0 ? SIGINT : interruption.signal);
  if (replacing_output_dir(out_dir)) {
    // No run was journaled, so the replacement is not committed: the previous output comes back.
    roll_back_output_dirs();
    std::cerr << "usvtrack: " << name << ": the study stopped before its first run was journaled; nothing of it "
              << "is kept, and the previous output of '" << printable(out_dir, 400) << "' is back.\n";
    return status;
  }
  if (!holds_study_journal(out_dir, nested_studies)) {
    roll_back_output_dirs();
    // Stopped while it was being prepared: no journal, so --resume would have nothing to go on.
    std::cerr << "usvtrack: " << name << ": the study stopped before its first run; nothing was run or kept, so "
              << "there is nothing to resume: run the same command again to start it.\n";
    return status;
  }
  std::string command = "usvtrack";
  bool has_resume = false;
  for (int i = 0; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--force") continue;  // a resumed study must not start afresh
    has_resume = has_resume || word == "--resume";
    command += ' ';
    command += shell_word(word);
  }
  if (!has_resume) command += " --resume";
  std::cerr << "usvtrack: " << name << ": the study stopped after " << interruption.done << " of "
            << interruption.total << " runs; the finished runs are kept in " << journal_path(interruption.out_dir)
            << " (no runs.csv, study.json or tables are written for an unfinished study).\n"
            << "usvtrack: to run the other " << interruption.total - interruption.done << " runs, resume with:\n  "
            << command << "\n";
  return status;
}

void add_figure_options(po::options_description& desc) {
  desc.add_options()("no-figures", po::bool_switch(), "do not draw the figures (DIR/figures/, scripts/plot.py)")(
      "plot-script", po::value<std::string>(), "the plotting script (default scripts/plot.py)");
}

bool draw_study_figures(const po::variables_map& vm, const std::string& out_dir, const std::string& command) {
  if (switched(vm, "no-figures")) return true;
  const std::string script =
      vm.count("plot-script") ? vm["plot-script"].as<std::string>() : data_file("scripts/plot.py");
  const PlottingTool tool = find_plotting_tool(script);
  if (!tool.available) {
    std::cerr << "usvtrack " << command << ": figures not drawn: " << tool.reason << "\n";
    return false;
  }
  const PlotResult plotted = plot_folder(tool, out_dir);
  if (!plotted.ok) {
    std::cerr << "usvtrack " << command << ": figures: " << plotted.message << "\n";
    return false;
  }
  return true;
}

int report_failed_runs(std::size_t failed, std::size_t runs, const std::string& listing) {
  if (failed == 0) return cli::exit_ok;
  std::cerr << "usvtrack: " << failed << " of " << runs << " runs failed; see " << listing << "\n";
  return cli::exit_run_failed;
}

}  // namespace usv
