#pragma once
// Plugins: shared libraries built out of tree against the installed framework
// (find_package(usvtrack), target usvtrack::plugin) that add controllers, disturbances,
// references or vessel models; see docs/PLUGINS.md.
//
// Every command that builds a scenario calls load_plugins() with the paths given by its
// --plugin options, before scenario_schema() or load_scenario_values(): a plugin's factories,
// and their keys, exist only once it is loaded.
#include <string>
#include <vector>

namespace usv {

// Loads each plugin in order and registers what it offers, of every kind.
// - A path is used as written (relative to the working directory). Nothing is searched
//   (no LD_LIBRARY_PATH, no default directory), so only libraries the user names are loaded.
// - A library is opened with dlopen(RTLD_NOW | RTLD_LOCAL); its usvtrack_plugin_abi_version()
//   must equal USVTRACK_PLUGIN_ABI_VERSION (core/plugin_abi.hpp) before anything else of it
//   is called, and every entry point must be a function of the library (ELF symbol type
//   STT_FUNC or STT_GNU_IFUNC) before it is called.
// - Throws ConfigError naming the path and what is wrong: no such file, not loadable
//   (the dynamic loader's message), no entry point, an entry point that is not a function,
//   another ABI version, nothing offered, a name that is empty, malformed, already registered
//   for its kind or already a config section, a key another factory has, invalid parameter
//   declarations. A refused plugin registers nothing; plugins before it stay loaded.
// - A path already loaded (same file) is skipped, so calling this again is harmless.
// Not thread-safe: call it from the main thread before simulations start.
void load_plugins(const std::vector<std::string>& paths);

// The files loaded so far (canonical paths), in load order.
std::vector<std::string> loaded_plugins();

}  // namespace usv
