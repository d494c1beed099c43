// usvtrack waves: make the realization a scenario's [waves] section describes and export it,
// so that the same sea can be rerun (waves.file = ...) or fed to another implementation.
#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/models/waves/wave_disturbance.hpp"
#include "usvtrack/models/waves/wave_file.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace po = boost::program_options;

namespace usv::cli {

namespace {

int command_waves(int argc, char** argv) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")("config,c", po::value<std::string>(), "scenario INI file, or the name of a bundled one (paper-5.1)")(
      "seed", po::value<long>(), "seed of the realization (overrides waves.seed)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a config key: --set key=value")(
      "export,e", po::value<std::string>()->required(), "CSV file to write (i,j,omega,theta,amplitude,phase)");
  po::variables_map vm;
  if (!parse_options(argc, argv, desc, vm,
                     "usage: usvtrack waves --config FILE [--seed N] [--set key=value ...] --export FILE.csv"))
    return exit_ok;
  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("seed")) overrides.push_back("waves.seed=" + std::to_string(vm["seed"].as<long>()));
  const std::string config = config_option(vm);

  const ParameterValues values = load_scenario_values(config, overrides);
  const waves::WaveModelSettings settings = waves::wave_settings_from(ParameterView(values, "waves."));
  const waves::WaveRealization realization = waves::realization_for(settings);
  const std::string out = vm["export"].as<std::string>();
  waves::write_wave_file(out, realization, waves::describe(settings));
  const double variance = waves::realized_variance(realization);
  const double h = settings.realization.spectrum.significant_height;
  std::cout << "waves: " << realization.size() << " components written to " << out
            << "; realized variance sum(zeta_A^2)/2 = " << variance << " m^2";
  if (settings.file.empty()) std::cout << " (" << variance / (h * h / 16.0) << " of Hs^2/16)";
  std::cout << "\n";
  return exit_ok;
}

}  // namespace

}  // namespace usv::cli

USVTRACK_REGISTER_COMMAND(waves, "make a wave realization and export it: --config FILE [--seed N] --export FILE.csv",
                          usv::cli::command_waves)
