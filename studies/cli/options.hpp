#pragma once
// Helpers shared by the CLI commands.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "usvtrack/core/parameters.hpp"

namespace usv::cli {

// Parses argv with desc into vm; prints the usage and returns false when --help was given.
// Throws ConfigError on a malformed command line.
bool parse_options(int argc, char** argv, const boost::program_options::options_description& desc,
                   boost::program_options::variables_map& vm, const char* usage);

// --plugin PATH (repeatable): declared by every command that builds a scenario, and loaded
// right after parsing, before the scenario schema is built (see studies/setup/plugin_loader.hpp).
void add_plugin_option(boost::program_options::options_description& desc);
void load_plugin_options(const boost::program_options::variables_map& vm);

// The config file of --config (a path, or a bundled config's name: config_path_argument,
// studies/storage/data_files.hpp); empty when --config is not given.
std::string config_option(const boost::program_options::variables_map& vm);

// The values of the config and the --set items, with --controller NAME (when not empty) as
// controller.name: checked before anything runs, a bad value named by the option that gave it.
ParameterValues command_line_values(const std::string& config, const std::vector<std::string>& overrides,
                                    const std::string& controller);

// Says on stderr when the scenario comes from no config file, or from one that sets no key.
void note_config_source(const ParameterValues& values, const std::string& command);

}  // namespace usv::cli
