#pragma once
// The files usvtrack brings with it (configs/, the plotting scripts of scripts/), found from where
// the executable is, or the application library for a program that loads it (the Python module),
// never through an absolute path compiled in: <prefix>/share/usvtrack beside an installed
// bin/usvtrack or lib/libusvtrack_studies.so, or the build tree's share/usvtrack (links to the source
// tree's configs/ and scripts/, made when the build is configured).
#include <string>
#include <vector>

namespace usv {

// The folders looked in, in order: <exe>/../share/usvtrack, <exe>/share/usvtrack, where <exe> is the
// folder of the running executable (/proc/self/exe); then <lib>/<libdir to datadir>/usvtrack (the
// installed layout) and <lib>/../share/usvtrack (the build tree), where <lib> is the folder of
// libusvtrack_studies.
std::vector<std::string> data_directories();

// The first of data_directories() that holds `relative` (for example "configs/reproduce.ini"); when
// none does, the first candidate's path, so that a message names where the file was expected.
std::string data_file(const std::string& relative);

// The first of data_directories() that holds configs/reproduce.ini; empty when none does.
std::string data_directory();

// The scenario configs the tool brings (configs/*.ini of the data directory but the reproduce
// plan), by name without ".ini", sorted: paper-5.1, paper-5.2.
std::vector<std::string> bundled_config_names();

// The config file a user gave (--config TEXT, Scenario.from_config(TEXT), for every front end the
// same): a name without a path separator and without ".ini" (paper-5.1) is a bundled config,
// configs/NAME.ini of the data directory, so that an installed tool runs the README's examples
// from anywhere; anything else is a path. Throws ConfigError for an empty text (which must never
// read as "no config file"), an unknown name (listing the bundled ones) and a path that does not
// exist (saying where the bundled configs are).
std::string config_path_argument(const std::string& given);

}  // namespace usv
