#pragma once
// Subcommands of the usvtrack CLI register themselves, one source file each:
//     USVTRACK_REGISTER_COMMAND(waves, "export or inspect a wave realization", command_waves)
// A command receives argv without the program name (argv[0] is the command name) and returns
// the exit status. It throws ConfigError for bad input (exit status 2).
#include <functional>
#include <map>
#include <string>

#include "usvtrack/core/macros.hpp"

namespace usv::cli {

struct Command {
  std::string summary;
  std::function<int(int, char**)> run;
};

std::map<std::string, Command>& command_registry();
bool register_command(const std::string& name, const std::string& summary, int (*run)(int, char**));

// Exit statuses shared by every command.
inline constexpr int exit_ok = 0;
inline constexpr int exit_run_failed = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_claim_violated = 3;  // verify --strict, ensemble --strict: a claim is violated
inline constexpr int exit_io_error = 4;        // the system failed a valid request (IoError: disk full, ...)

}  // namespace usv::cli

#define USVTRACK_REGISTER_COMMAND(name, summary, function)                                  \
  namespace {                                                                               \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_command_, __LINE__) =                \
      ::usv::cli::register_command(#name, summary, &function);                              \
  }
