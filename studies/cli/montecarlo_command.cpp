// usvtrack montecarlo: N realizations of a random disturbance for one controller.
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/drivers/montecarlo.hpp"
#include "usvtrack/studies/cli/study_options.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_montecarlo(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "seeds", po::value<long>()->required(), "number of realizations N")(
      "first-seed", po::value<long>()->default_value(1), "the first seed (seeds first .. first + N - 1)")(
      "seed-key", po::value<std::string>(), "the config key of the seed (default: <disturbance.type>.seed)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key for every run: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory");
  add_study_options(desc);
  add_figure_options(desc);
  add_plugin_option(desc);
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack montecarlo --config FILE --controller NAME --seeds N --out DIR\n"
                     "Runs N realizations of the disturbance. Writes what a sweep over the seed writes (runs.csv,\n"
                     "timings.csv, study.json, runs/NNN/ with summary.json and errors.csv), DIR/statistics.csv and\n"
                     "DIR/statistics.md: per DOF the settled fraction with its 95% Wilson interval, the settling\n"
                     "times of the settled runs and the Kaplan-Meier median over all runs; for every other metric\n"
                     "n, mean with its 95% Student-t interval, standard deviation (n - 1), min, 5/25/50/75/95%\n"
                     "quantiles and max over the completed runs; and DIR/envelope.csv, the mean, standard deviation\n"
                     "and extremes of each tracking error over the realizations. The runs write no timeseries.csv\n"
                     "unless the config or --set output.timeseries=true asks for it. An interrupted study\n"
                     "(SIGINT/SIGTERM: exit status 130/143, or a kill) goes on with the same command and --resume.\n"
                     "Figures (DIR/figures/, PNG and SVG, with scripts/plot.py unless --no-figures): iae_histogram,\n"
                     "settling_ecdf (the fraction of the runs settled by t, per DOF) and error_envelope."))
    return exit_ok;
  load_plugin_options(vm);

  MonteCarloRequest request;
  request.config = config_option(vm);
  if (vm.count("controller")) request.controller = vm["controller"].as<std::string>();
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("seed-key")) request.seed_key = vm["seed-key"].as<std::string>();
  request.seeds = vm["seeds"].as<long>();
  request.first_seed = vm["first-seed"].as<long>();
  request.out_dir = vm["out"].as<std::string>();
  request.options = study_options_from(vm, "montecarlo");
  if (request.seeds < 1) throw ConfigError("--seeds: the number of realizations must be at least 1");
  note_config_source(command_line_values(request.config, request.overrides, request.controller), "montecarlo");
  resolve_seed_key(request);
  // Before the folder is made: a signal then stops the study before its first run and discards it.
  install_interrupt_handlers();
  prepare_study_output(vm, request.out_dir);
  StudyTally tally;
  try {
    tally = run_montecarlo(request);
  } catch (const StudyInterrupted& e) {
    return report_interruption(e, request.out_dir, false, argc, argv);
  }
  std::cout << "montecarlo: " << tally.runs << " realizations, " << tally.failed << " failed; wrote "
            << request.out_dir << "/statistics.csv\n";
  const bool figures = draw_study_figures(vm, request.out_dir, "montecarlo");
  const int status = report_failed_runs(tally.failed, tally.runs, "runs.csv");
  return status != exit_ok ? status : figures ? exit_ok : exit_run_failed;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(montecarlo, "N disturbance realizations, statistics of every metric: --seeds N --out DIR",
                          distributed<command_montecarlo>)

}  // namespace usv::cli
