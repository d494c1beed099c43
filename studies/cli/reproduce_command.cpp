// usvtrack reproduce: everything of the paper's section 5 and REPORT.md.
#include <filesystem>
#include <iostream>
#include <string>

#include <boost/program_options.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/storage/data_files.hpp"
#include "usvtrack/studies/drivers/reproduce.hpp"
#include "usvtrack/studies/cli/study_options.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

// A file of the source tree: relative to the working directory when it is there (a checkout),
// else in the tree this binary was built from.
int command_reproduce(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("out,o", po::value<std::string>()->required(), "output directory")(
      "plan", po::value<std::string>(), "the plan (default configs/reproduce.ini)")(
      "plot-script", po::value<std::string>(), "the plotting script (default scripts/plot.py)")(
      "no-figures", "do not draw the figures")(
      "strict", "exit status 1 also when a study could not run (missing config or controller)");
  add_study_options(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack reproduce --out DIR\n"
                     "Runs every study of the paper's section 5 listed in configs/reproduce.ini (Tables 2-5, cases\n"
                     "1-9), draws figures 4-20 with scripts/plot.py and writes DIR/REPORT.md with each number beside\n"
                     "the paper's. A study whose config or controller is missing is reported and skipped. Exit status\n"
                     "1 when a run failed or a figure could not be drawn. An interrupted reproduction (SIGINT/SIGTERM:\n"
                     "exit status 130/143, or a kill) goes on with the same command and --resume."))
    return exit_ok;

  ReproduceRequest request;
  request.plan_path = vm.count("plan") ? vm["plan"].as<std::string>() : data_file("configs/reproduce.ini");
  request.plot_script = vm.count("plot-script") ? vm["plot-script"].as<std::string>() : data_file("scripts/plot.py");
  request.figures = vm.count("no-figures") == 0;
  request.out_dir = vm["out"].as<std::string>();
  request.options = study_options_from(vm, "reproduce");
  read_reproduce_plan(request.plan_path);  // a bad plan is refused before the output directory is touched
  // Before the folder is made: a signal then stops the study before its first run and discards it.
  install_interrupt_handlers();
  prepare_study_output(vm, request.out_dir, true);
  ReproduceOutcome outcome;
  try {
    outcome = run_reproduce(request);
  } catch (const StudyInterrupted& e) {
    return report_interruption(e, request.out_dir, true, argc, argv);
  }
  std::cout << "reproduce: " << outcome.studies.size() - outcome.not_run << " of " << outcome.studies.size()
            << " studies ran, " << outcome.failed_runs << " runs failed; wrote " << request.out_dir << "/REPORT.md\n";
  if (outcome.failed_runs > 0 || outcome.figure_failure) return exit_run_failed;
  if (vm.count("strict") && outcome.not_run > 0) return exit_run_failed;
  return exit_ok;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(reproduce, "the paper's section 5 (Tables 2-5, cases 1-9, figures): --out DIR",
                          distributed<command_reproduce>)

}  // namespace usv::cli
