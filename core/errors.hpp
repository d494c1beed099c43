#pragma once
// Errors the framework reports to its user. ConfigError is bad input (exit status 2, nothing
// run); SolverError is a numerical failure of a run that did start; IoError is the system failing
// a valid request: an output that cannot be written or renamed, a full disk, a lost folder (exit
// status 4: the input was fine, the same command may succeed elsewhere).
#include <stdexcept>
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace usv
USVTRACK_API_END
