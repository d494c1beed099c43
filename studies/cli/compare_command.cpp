// usvtrack compare: the same scenario for each of several controllers.
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/cli/study_options.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_compare(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>()->required(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "controllers", po::value<std::string>()->required(),
      "comma-separated controllers (usvtrack list), each NAME or NAME[key=value,...] with keys of its own section")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key for every run: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory");
  add_study_options(desc);
  add_figure_options(desc);
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack compare --config FILE --controllers a,b,c [--set key=value ...] --out DIR\n"
                     "Runs the same scenario (same disturbance realization, same initial state) for each controller.\n"
                     "An entry NAME[key=value,...] is that controller with those keys of its section set for its run\n"
                     "only: --controllers 'ai-ftsmc,ai-ftsmc[anti_windup=conditional]' compares the law as written with\n"
                     "its anti-windup variant.\n"
                     "Writes DIR/metrics.csv (one row per controller), DIR/table.md (the layout of the paper's Tables\n"
                     "2-5), DIR/timings.csv, DIR/study.json and one run folder DIR/<controller>/ each. Exit status 1\n"
                     "when a run failed (its row says why; the other runs still run) or the figures could not be\n"
                     "drawn. An interrupted study (SIGINT/SIGTERM: exit status 130/143, or a kill) goes on with the\n"
                     "same command and --resume.\n"
                     "Figures (DIR/figures/, PNG and SVG, with scripts/plot.py unless --no-figures), every run on the\n"
                     "same axes: trajectory, errors, sliding, inputs, velocity; wave_loads under waves; adaptive for\n"
                     "a controller with an adaptive estimate."))
    return exit_ok;
  load_plugin_options(vm);

  CompareRequest request;
  request.config = config_option(vm);
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  request.controllers = split_controller_list(vm["controllers"].as<std::string>());
  request.out_dir = vm["out"].as<std::string>();
  request.options = study_options_from(vm, "compare");
  // The config is checked before the output directory is touched.
  check_compare_request(request);
  note_config_source(load_scenario_values(request.config, request.overrides), "compare");
  // Before the folder is made: a signal then stops the study before its first run and discards it.
  install_interrupt_handlers();
  prepare_study_output(vm, request.out_dir);
  StudyOutcome outcome;
  try {
    outcome = run_compare(request);
  } catch (const StudyInterrupted& e) {
    return report_interruption(e, request.out_dir, false, argc, argv);
  }
  for (std::size_t i = 0; i < outcome.runs.size(); ++i) {
    const auto& r = outcome.results[i];
    std::cout << outcome.runs[i].label << ": " << to_string(r.status);
    if (r.status == RunStatus::completed)
      std::cout << "; IAE = [" << r.metrics.iae.transpose() << "]; ITAE = [" << r.metrics.itae.transpose() << "]";
    else
      std::cout << ": " << r.reason;
    std::cout << "\n";
  }
  std::cout << "wrote " << request.out_dir << "/metrics.csv and table.md\n";
  const bool figures = draw_study_figures(vm, request.out_dir, "compare");
  const int status = report_failed_runs(count_failed(outcome.results), outcome.results.size(), "metrics.csv");
  return status != exit_ok ? status : figures ? exit_ok : exit_run_failed;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(compare, "one scenario, several controllers: --config FILE --controllers a,b,c --out DIR",
                          distributed<command_compare>)

}  // namespace usv::cli
