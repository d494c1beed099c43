// A library whose usvtrack_plugin_abi_version is a data object, not a function. dlsym finds it
// all the same; the loader must read the symbol's type and refuse it instead of calling data as
// code.
#include "usvtrack/core/plugin_abi.hpp"

extern "C" {
[[gnu::visibility("default")]] extern const int usvtrack_plugin_abi_version;
const int usvtrack_plugin_abi_version = USVTRACK_PLUGIN_ABI_VERSION;
}
