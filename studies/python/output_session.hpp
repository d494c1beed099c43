#pragma once
// One call of the Python module that writes a folder is one command of the command line: its
// folders are made ready, locked and, with force=True, their previous contents moved aside for
// the call; at its end what the end of the process does for a command is done
// (release_output_dirs, studies/storage/output_dir.hpp), and bad input found after the folder was
// made ready removes what the call created and puts back what it moved aside, as the command does.
#include <utility>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/output_dir.hpp"

namespace usv::python {

template <class Call>
auto in_output_session(Call&& call) {
  try {
    auto result = std::forward<Call>(call)();
    release_output_dirs();
    return result;
  } catch (const ConfigError&) {
    discard_created_output_dirs();
    release_output_dirs();
    throw;
  } catch (...) {
    release_output_dirs();
    throw;
  }
}

}  // namespace usv::python
