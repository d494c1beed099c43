#include "usvtrack/studies/setup/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/plugin_abi.hpp"
#include "usvtrack/studies/setup/scenario.hpp"
#include "usvtrack/build_info.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

// Loaded plugins stay open for the life of the process: their factories' code lives in them.
std::vector<std::string>& loaded_paths() {
  static std::vector<std::string> paths;
  return paths;
}

class PluginError {
 public:
  explicit PluginError(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const { throw ConfigError("plugin '" + printable(path_, 400) + "': " + what); }

 private:
  std::string path_;
};

// Closes the library unless release() was called (after everything was accepted).
class LibraryHandle {
 public:
  explicit LibraryHandle(void* handle) : handle_(handle) {}
  ~LibraryHandle() {
    if (handle_) dlclose(handle_);
  }
  LibraryHandle(const LibraryHandle&) = delete;
  LibraryHandle& operator=(const LibraryHandle&) = delete;
  void* get() const { return handle_; }
  void release() { handle_ = nullptr; }

 private:
  void* handle_;
};

void* find_symbol(void* handle, const char* name) {
  dlerror();
  return dlsym(handle, name);
}

// A controller name becomes a config section ("[name]", "name.key"): keep it plain.
bool is_plain_name(const std::string& name) {
  if (name.empty() || !std::isalnum(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; });
}

std::set<std::string> config_sections() {
  std::set<std::string> sections;
  const ParameterSchema schema = scenario_schema();
  for (const auto& spec : schema.specs()) sections.insert(spec.key.substr(0, spec.key.find('.')));
  return sections;
}

void check_factories(const std::vector<ControllerFactory>& factories, const PluginError& error) {
  if (factories.empty()) error.fail("it registers no controller (no USVTRACK_REGISTER_CONTROLLER line was linked in)");
  const std::set<std::string> sections = config_sections();
  std::set<std::string> seen;
  for (const auto& f : factories) {
    if (!is_plain_name(f.name)) {
      std::string what = "controller name '";
      what.append(f.name).append("' is not allowed; allowed: letters, digits, '-' and '_', starting with a letter or digit");
      error.fail(what);
    }
    if (!seen.insert(f.name).second) error.fail("it registers the controller name '" + f.name + "' twice");
    if (ControllerRegistry::instance().find(f.name))
      error.fail("a controller named '" + f.name + "' is already registered; give the plugin's controller another name");
    if (sections.count(f.name))
      error.fail("controller name '" + f.name + "' is already a config section; give the controller another name");
    if (!f.create) error.fail("controller '" + f.name + "' has no create function");
    // Its keys must be distinct and its defaults valid, as for any in-tree controller.
    ParameterSchema own;
    try {
      for (auto spec : f.parameters) {
        if (spec.key.empty() || spec.key.find('.') != std::string::npos)
          error.fail("controller '" + f.name + "' declares the key '" + spec.key +
                     "'; keys are relative to the controller's section: non-empty, without '.'");
        spec.key = f.name + "." + spec.key;
        own.add(std::move(spec));
      }
      (void)ParameterValues::resolve(own, {});
    } catch (const std::logic_error& e) {
      error.fail("controller '" + f.name + "': " + e.what());
    } catch (const ConfigError& e) {
      error.fail("controller '" + f.name + "' has an invalid default: " + e.what());
    }
  }
}

void load_plugin(const std::string& path) {
  const PluginError error(path);
  if (path.empty()) throw ConfigError("plugin path is empty; allowed: the path of a plugin library (.so)");
  std::error_code ec;
  const fs::path file(path);
  if (!fs::exists(file, ec)) error.fail("no such file");
  if (!fs::is_regular_file(file, ec)) error.fail("not a regular file");
  const std::string canonical = fs::canonical(file, ec).string();
  if (ec) error.fail("cannot resolve the path: " + ec.message());
  auto& loaded = loaded_paths();
  if (std::find(loaded.begin(), loaded.end(), canonical) != loaded.end()) return;

  // The canonical path contains a '/', so dlopen searches no directory.
  detail::DirectRegistrationBarrier barrier;
  LibraryHandle library(dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!library.get()) {
    const char* why = dlerror();
    error.fail(std::string("cannot be loaded: ") + (why ? why : "unknown reason") +
               " (a library built against another usvtrack version may miss symbols: rebuild it against this one)");
  }
  const int direct_registrations = barrier.dropped();

  auto version_fn = reinterpret_cast<plugin_abi::VersionFunction>(find_symbol(library.get(), plugin_abi::version_symbol));
  if (!version_fn) {
    if (direct_registrations > 0)
      error.fail(std::string("not a usvtrack plugin: no entry point ") + plugin_abi::version_symbol +
                 "; its USVTRACK_REGISTER_CONTROLLER lines were compiled without USVTRACK_BUILDING_PLUGIN: "
                 "link the library to usvtrack::plugin (docs/PLUGINS.md)");
    error.fail(std::string("not a usvtrack plugin: no entry point ") + plugin_abi::version_symbol +
               " (a plugin links to usvtrack::plugin and registers with USVTRACK_REGISTER_CONTROLLER, "
               "see docs/PLUGINS.md)");
  }
  const int version = version_fn();
  if (version != plugin_abi::version) {
    std::string built_with;
    if (auto fv = reinterpret_cast<plugin_abi::FrameworkVersionFunction>(
            find_symbol(library.get(), plugin_abi::framework_version_symbol)))
      if (const char* v = fv()) built_with = std::string(" (usvtrack ") + v + ")";
    error.fail("built for plugin ABI version " + std::to_string(version) + built_with + ", but this usvtrack " +
               build::version + " loads ABI version " + std::to_string(plugin_abi::version) +
               "; rebuild the plugin against this installation");
  }
  if (direct_registrations > 0)
    error.fail("it registers controllers at load time: some of its sources were compiled without "
               "USVTRACK_BUILDING_PLUGIN; link every one of its targets to usvtrack::plugin");
  auto controllers_fn =
      reinterpret_cast<plugin_abi::ControllersFunction>(find_symbol(library.get(), plugin_abi::controllers_symbol));
  if (!controllers_fn) error.fail(std::string("no entry point ") + plugin_abi::controllers_symbol);

  std::vector<ControllerFactory> factories;
  try {
    controllers_fn(&factories);
  } catch (const std::exception& e) {
    error.fail(std::string("declaring its controllers failed: ") + e.what());
  }
  check_factories(factories, error);
  // Nothing below throws a ConfigError: the plugin is accepted as a whole.
  for (auto& f : factories) ControllerRegistry::instance().add(std::move(f));
  library.release();
  loaded.push_back(canonical);
}

}  // namespace

void load_plugins(const std::vector<std::string>& paths) {
  for (const auto& path : paths) load_plugin(path);
}

std::vector<std::string> loaded_plugins() { return loaded_paths(); }

}  // namespace usv
