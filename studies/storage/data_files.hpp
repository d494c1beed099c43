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

}  // namespace usv
