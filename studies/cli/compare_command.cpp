// usvtrack compare: the same scenario for each of several controllers.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/distributed_command.hpp"
#include "usvtrack/studies/drivers/compare.hpp"
#include "usvtrack/studies/cli/study_command.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_compare(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help");
  add_study_input_options(desc, true, false);
  desc.add_options()("controllers", po::value<std::string>()->required(),
                     "comma-separated controllers (usvtrack list), each NAME or NAME[key=value,...] with keys of its "
                     "own section");
  add_study_output_options(desc);
  po::variables_map vm;
  if (!parse_study_command(argc, argv, desc, vm,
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
  CompareRequest request;
  read_study_request(vm, "compare", request);
  request.controllers = split_controller_list(vm["controllers"].as<std::string>());
  return run_planned_study_command(plan_compare(request), vm, argc, argv);
}

}  // namespace

USVTRACK_REGISTER_COMMAND(compare, "one scenario, several controllers: --config FILE --controllers a,b,c --out DIR",
                          distributed<command_compare>)

}  // namespace usv::cli
