#pragma once
// Helpers shared by the CLI commands.
#include <boost/program_options.hpp>

namespace usv::cli {

// Parses argv with desc into vm; prints the usage and returns false when --help was given.
// Throws ConfigError on a malformed command line.
bool parse_options(int argc, char** argv, const boost::program_options::options_description& desc,
                   boost::program_options::variables_map& vm, const char* usage);

}  // namespace usv::cli
