// A library with a proper version entry point but a data object where the disturbances' entry
// point should be. The loader must check every entry point it looks up, not only the first.
#include "usvtrack/core/plugin_abi.hpp"

extern "C" {
[[gnu::visibility("default")]] int usvtrack_plugin_abi_version() { return USVTRACK_PLUGIN_ABI_VERSION; }
[[gnu::visibility("default")]] extern const char usvtrack_plugin_disturbances[];
const char usvtrack_plugin_disturbances[] = "not code";
}
