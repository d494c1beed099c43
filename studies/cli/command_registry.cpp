#include "usvtrack/studies/cli/command_registry.hpp"

#include <stdexcept>

namespace usv::cli {

std::map<std::string, Command>& command_registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

bool register_command(const std::string& name, const std::string& summary, int (*run)(int, char**)) {
  if (!command_registry().emplace(name, Command{summary, run}).second)
    throw std::logic_error("command '" + name + "' is registered twice");
  return true;
}

}  // namespace usv::cli
