#pragma once
// Errors the framework reports to its user. ConfigError is bad input (exit status 2,
// nothing run); SolverError is a numerical failure of a run that did start.
#include <stdexcept>
#include <string>

namespace usv {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace usv
