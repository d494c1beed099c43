// A plugin that reports another ABI version than the framework's. The loader must refuse it
// from the version alone: its controller entry point aborts the process if it is ever called.
#include <cstdlib>
#include <vector>

#include "usvtrack/core/plugin_abi.hpp"

extern "C" {
[[gnu::visibility("default")]] int usvtrack_plugin_abi_version() { return USVTRACK_PLUGIN_ABI_VERSION + 1; }
[[gnu::visibility("default")]] const char* usvtrack_plugin_framework_version() { return "99.0.0"; }
[[gnu::visibility("default")]] void usvtrack_plugin_controllers(std::vector<usv::ControllerFactory>*) { std::abort(); }
}
