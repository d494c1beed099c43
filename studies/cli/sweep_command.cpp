// usvtrack sweep: one controller over the Cartesian product of grids of config keys.
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/studies/cli/study_options.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_sweep(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "controller", po::value<std::string>(), "controller name (overrides controller.name)")(
      "grid", po::value<std::vector<std::string>>()->composing(), "KEY=VALUES, repeatable (syntax below)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key for every run: --set key=value")(
      "out,o", po::value<std::string>()->required(), "output directory");
  add_study_options(desc);
  add_figure_options(desc);
  add_plugin_option(desc);
  po::variables_map vm;
  const std::string usage =
      std::string("usage: usvtrack sweep --config FILE --controller NAME --grid KEY=VALUES [--grid ...] --out DIR\n"
                  "Runs the Cartesian product of the grids. Writes DIR/runs.csv (one row per run: index, grid values,\n"
                  "controller, status, reason, metrics; the same for any --jobs), DIR/timings.csv (wall-clock time\n"
                  "of each run), DIR/study.json and DIR/runs/NNN/ (as usvtrack run writes). Exit status 1 when a\n"
                  "run failed (its row says why; the other runs still run). DIR/journal records each finished run:\n"
                  "after SIGINT/SIGTERM (exit status 130/143) or a kill, the same command with --resume runs only\n"
                  "the others.\n"
                  "Figures (DIR/figures/, PNG and SVG, with scripts/plot.py unless --no-figures): metrics_vs_KEY for\n"
                  "each grid key (the settling times, censored runs marked, and the IAE against the key's values);\n"
                  "from the runs' time series trajectory, errors, sliding, inputs, velocity, wave_loads (under\n"
                  "waves) and adaptive (an adaptive estimate), lines coloured by the first key beyond 10 runs.\n\n") +
      grid_syntax_help();
  if (!parse_options(argc, argv, desc, vm, usage.c_str())) return exit_ok;
  load_plugin_options(vm);

  SweepRequest request;
  request.config = config_option(vm);
  if (vm.count("controller")) request.controller = vm["controller"].as<std::string>();
  if (vm.count("set")) request.overrides = vm["set"].as<std::vector<std::string>>();
  std::vector<std::string> grids;
  if (vm.count("grid")) grids = vm["grid"].as<std::vector<std::string>>();
  request.axes = parse_grids(grids, scenario_schema());
  check_sweep_request(request);
  request.out_dir = vm["out"].as<std::string>();
  request.options = study_options_from(vm, "sweep");
  note_config_source(command_line_values(request.config, request.overrides, request.controller), "sweep");
  // Before the folder is made: a signal then stops the study before its first run and discards it.
  install_interrupt_handlers();
  prepare_study_output(vm, request.out_dir);
  StudyTally tally;
  try {
    tally = run_sweep(request);
  } catch (const StudyInterrupted& e) {
    return report_interruption(e, request.out_dir, false, argc, argv);
  }
  std::cout << "sweep: " << tally.runs << " runs, " << tally.failed << " failed; wrote " << request.out_dir
            << "/runs.csv\n";
  const bool figures = draw_study_figures(vm, request.out_dir, "sweep");
  const int status = report_failed_runs(tally.failed, tally.runs, "runs.csv");
  return status != exit_ok ? status : figures ? exit_ok : exit_run_failed;
}

}  // namespace

USVTRACK_REGISTER_COMMAND(sweep, "one controller over grids of config keys: --grid key=v1,v2 ... --out DIR",
                          distributed<command_sweep>)

}  // namespace usv::cli
