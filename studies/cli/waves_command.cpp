// usvtrack waves: make the realization a scenario's [waves] section describes and export it,
// so that the same sea can be rerun (waves.file = ...) or fed to another implementation.
#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/models/waves/wave_disturbance.hpp"
#include "usvtrack/models/waves/wave_file.hpp"
#include "usvtrack/studies/cli/command_registry.hpp"
#include "usvtrack/studies/cli/options.hpp"
#include "usvtrack/studies/execution/run.hpp"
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
  OverrideUse use;
  for (const auto& item : overrides) use.add(item, "--set");
  OverrideOrigins origins;
  if (vm.count("seed")) {
    overrides.push_back("waves.seed=" + std::to_string(vm["seed"].as<long>()));
    use.add(overrides.back(), "--seed");
    origins["waves.seed"] = "--seed";
  }
  const std::string config = config_option(vm);

  const ParameterSchema schema = scenario_schema();
  const ParameterValues values = load_scenario_values(config, overrides, origins);
  // The export is the realization [waves] describes, whatever disturbance the config runs: a key
  // acts on it when it acts on a run under waves, and only the keys of [waves] and the size limit do.
  use.record(schema, values.with("disturbance.type", "waves", schema));
  use.refuse_unused();
  for (const auto& item : overrides) {
    const std::string key = override_key(item);
    if (key.rfind("waves.", 0) != 0 && key != "output.max_bytes")
      throw ConfigError("--set '" + printable(item) + "': key '" + printable(key) +
                        "' has no effect on the exported sea; allowed: the keys of [waves] and output.max_bytes");
  }
  const waves::WaveModelSettings settings = waves::wave_settings_from(ParameterView(values, "waves."));
  // Checked before the sea is made, from its size (a file's realization is read first).
  OutputEstimate estimate;
  const std::string comment_bound(512, ' ');  // describe() writes a few lines of settings
  if (settings.file.empty()) {
    const auto& r = settings.realization;
    const double components =
        static_cast<double>(r.frequency_bands) * (r.crest == waves::CrestKind::long_crested ? 1 : r.directions);
    estimate.wave_file = static_cast<double>(waves::wave_file_size_bound(0, comment_bound)) +
                         components * static_cast<double>(waves::wave_file_row_max_bytes);
    check_output_size(values, estimate, "waves --export");
  }
  const waves::WaveRealization realization = waves::realization_for(settings);
  const std::string comment = waves::describe(settings);
  estimate.wave_file = static_cast<double>(waves::wave_file_size_bound(realization.size(), comment));
  check_output_size(values, estimate, "waves --export");
  const std::string out = vm["export"].as<std::string>();
  waves::write_wave_file(out, realization, comment);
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
