#pragma once
// `usvtrack run --from SUMMARY`: the values of a run read back from its summary.json. A rerun
// records the original's account of where its values came from, so it takes a summary only when
// that summary describes the whole run: every key of this build's scenario, each a string as
// `usvtrack run` writes it; the plugins the run used, loaded now; where its values came from
// ("config"); and the checksum of every input file it read ("input_files"). A summary that lacks
// any of these would be rerun with defaults, plugins or files the original did not have, while
// the new summary says it is the same run.
#include <string>

#include "usvtrack/core/parameters.hpp"

namespace usv {

// The resolved values of the run the summary at path records, with its provenance (the original's
// config file and key counts, and the summary itself). Throws ConfigError naming the summary and
// what it lacks or holds wrongly: a key of the scenario that is missing (the keys, or how many and
// the first few), unknown to this build or not a string; a plugin the run used and this command
// did not load, or one loaded that the run did not use (by file name); a "config" record that is
// missing or malformed (a count that is not a whole number >= 0, keys from no file); an input file
// without its recorded checksum, or one whose checksum changed. A summary written by another
// version or revision is accepted with a warning on stderr naming both.
ParameterValues values_from_summary(const std::string& path);

}  // namespace usv
