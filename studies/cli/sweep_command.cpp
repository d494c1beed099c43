// usvtrack sweep: one controller over the Cartesian product of grids of config keys.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/cli/study_command.hpp"
#include "usvtrack/studies/drivers/sweep.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_sweep(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  add_study_input_options(desc, false, true);
  desc.add_options()("grid", po::value<std::vector<std::string>>()->composing(), "KEY=VALUES, repeatable (syntax below)");
  add_study_output_options(desc);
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
  if (!parse_study_command(argc, argv, desc, vm, usage.c_str())) return exit_ok;
  SweepRequest request;
  read_study_request(vm, "sweep", request);
  if (vm.count("grid")) request.grids = vm["grid"].as<std::vector<std::string>>();
  return run_planned_study_command(plan_sweep(request), vm, argc, argv);
}

}  // namespace

USVTRACK_REGISTER_COMMAND(sweep, "one controller over grids of config keys: --grid key=v1,v2 ... --out DIR",
                          distributed<command_sweep>)

}  // namespace usv::cli
