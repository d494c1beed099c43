#include "usvtrack/studies/setup/plugin_loader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "usvtrack/core/controller_registry.hpp"
#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/plugin_abi.hpp"
#include "usvtrack/core/reference_registry.hpp"
#include "usvtrack/core/user_code.hpp"
#include "usvtrack/core/vessel_registry.hpp"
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

std::string elf_type_name(unsigned type) {
  switch (type) {
    case STT_OBJECT: return "a data object";
    case STT_COMMON: return "a common data object";
    case STT_TLS: return "a thread-local variable";
    case STT_NOTYPE: return "a symbol without a type";
    case STT_SECTION: return "a section";
    default: return "a symbol of ELF type " + std::to_string(type);
  }
}

// The address of the plugin's function `name`, or nullptr when the plugin has no such symbol.
// Calling anything but a function of the plugin's own code would run data as code (a segfault,
// at best), so the symbol's ELF type is read first: it must be STT_FUNC or STT_GNU_IFUNC, in the
// plugin's own file.
void* find_function(const LibraryHandle& library, const std::string& file, const char* name,
                    const PluginError& error) {
  dlerror();
  void* address = dlsym(library.get(), name);
  if (!address) return nullptr;
  Dl_info info{};
  void* entry = nullptr;
  const bool found = dladdr1(address, &info, &entry, RTLD_DL_SYMENT) != 0;
  const auto* symbol = static_cast<const ElfW(Sym)*>(entry);
  if (!found || !symbol)
    error.fail(std::string("its entry point ") + name +
               " is not a function (no symbol of the library's dynamic symbol table holds its address); a plugin's "
               "entry points are functions, defined by the registration macros (link it to usvtrack::plugin, "
               "docs/PLUGINS.md)");
  const unsigned type = ELF64_ST_TYPE(symbol->st_info);  // the same bits in 32-bit ELF
  if (type != STT_FUNC && type != STT_GNU_IFUNC)
    error.fail(std::string("its entry point ") + name + " is " + elf_type_name(type) +
               ", not a function; a plugin's entry points are functions, defined by the registration macros "
               "(link it to usvtrack::plugin, docs/PLUGINS.md)");
  std::error_code ec;
  if (!info.dli_fname || !fs::equivalent(info.dli_fname, file, ec))
    error.fail(std::string("its entry point ") + name + " is defined in another library ('" +
               printable(info.dli_fname ? info.dli_fname : "unknown", 400) + "'), not in the plugin itself");
  return address;
}

std::set<std::string> config_sections(const ParameterSchema& schema) {
  std::set<std::string> sections;
  for (const auto& spec : schema.specs()) sections.insert(spec.key.substr(0, spec.key.find('.')));
  return sections;
}

// Everything a plugin offers, collected from its entry points.
struct PluginOffer {
  std::vector<ControllerFactory> controllers;
  std::vector<DisturbanceFactory> disturbances;
  std::vector<ReferenceFactory> references;
  std::vector<VesselFactory> vessels;

  bool empty() const { return controllers.empty() && disturbances.empty() && references.empty() && vessels.empty(); }
};

// The entry point of one kind, checked to be a function (nullptr: the plugin offers none).
template <class Factory>
plugin_abi::FactoriesFunction<Factory> entry_point(const LibraryHandle& library, const std::string& file,
                                                   const char* symbol, const PluginError& error) {
  return reinterpret_cast<plugin_abi::FactoriesFunction<Factory>>(find_function(library, file, symbol, error));
}

template <class Factory>
void collect(plugin_abi::FactoriesFunction<Factory> entry, std::vector<Factory>& out, const PluginError& error) {
  if (!entry) return;
  try {
    entry(&out);
  } catch (...) {  // whatever it throws: the plugin's code ran, ours did not
    error.fail("declaring its " + Registry<Factory>::instance().layout().kind + "s failed: " + describe_current_exception());
  }
}

// What the checks of one plugin see: the config as it is with what the plugin's earlier
// factories add, and the names that own a section with the kind that owns it (controllers and
// disturbances share the sections' names).
struct CheckContext {
  ParameterSchema schema;
  std::set<std::string> sections;
  std::map<std::string, std::string> section_owners;  // name -> "controller", "disturbance of the plugin", ...
  const PluginError& error;
};

template <class Factory>
void check_kind(const std::vector<Factory>& factories, CheckContext& context) {
  const auto& registry = Registry<Factory>::instance();
  const KindLayout& layout = registry.layout();
  const std::string& kind = layout.kind;
  const PluginError& error = context.error;
  std::set<std::string> seen;
  for (const auto& f : factories) {
    if (const std::string problem = name_problem(f.name); !problem.empty())
      error.fail(kind + " name '" + printable(f.name) + "' is not allowed: " + problem + "; allowed: " + name_rule());
    if (!seen.insert(f.name).second) error.fail("it registers the " + kind + " name '" + f.name + "' twice");
    if (registry.find(f.name))
      error.fail("a " + kind + " named '" + f.name + "' is already registered; give the plugin's " + kind +
                 " another name");
    if (!layout.has_shared_section()) {
      // The name is a section: no other section, controller or disturbance may have it.
      if (context.sections.count(f.name))
        error.fail(kind + " name '" + f.name + "' is already a config section; give the " + kind + " another name");
      if (const auto owner = context.section_owners.find(f.name); owner != context.section_owners.end())
        error.fail(kind + " name '" + f.name + "' is already the name of a " + owner->second + " (both would own section [" +
                   f.name + "]); give the " + kind + " another name");
      context.section_owners.emplace(f.name, kind + " of the plugin");
    }
    if (!f.create) error.fail(kind + " '" + f.name + "' has no create function");
    // Its keys must be distinct and its defaults valid, as for any in-tree factory; in a shared
    // section they must also differ from every other type's.
    const std::string section = registry.section_of(f.name);
    // A key is a name too: a controller variant's folder is made of its keys (compare).
    for (const auto& spec : f.parameters)
      if (const std::string problem = name_problem(spec.key); !problem.empty())
        error.fail(kind + " '" + f.name + "' declares the key '" + printable(spec.key) + "', which is not allowed: " +
                   problem + "; keys are relative to the " +
                   (layout.has_shared_section() ? "section [" + section + "]" : kind + "'s section") + ", allowed: " +
                   name_rule());
    std::vector<ParameterSpec> keyed = registry.parameter_specs(f);
    for (const auto& spec : keyed)
      if (context.schema.find(spec.key))
        error.fail(kind + " '" + f.name + "' declares the key '" + spec.key.substr(section.size() + 1) + "', but " +
                   spec.key + " is already a config key; give the key another name");
    ParameterSchema own;
    try {
      for (const auto& spec : keyed) own.add(spec);
      (void)ParameterValues::resolve(own, {});
    } catch (const std::logic_error& e) {
      error.fail(kind + " '" + f.name + "': " + e.what());
    } catch (const ConfigError& e) {
      error.fail(kind + " '" + f.name + "' has an invalid default: " + e.what());
    }
    context.schema.add_all(keyed);
  }
}

void check_offer(const PluginOffer& offer, const PluginError& error) {
  if (offer.empty())
    error.fail("it registers nothing (no USVTRACK_REGISTER_CONTROLLER, USVTRACK_REGISTER_DISTURBANCE, "
               "USVTRACK_REGISTER_REFERENCE or USVTRACK_REGISTER_VESSEL line was linked in)");
  CheckContext context{scenario_schema(), {}, {}, error};
  context.sections = config_sections(context.schema);
  for (const auto& name : ControllerRegistry::instance().names()) context.section_owners.emplace(name, "controller");
  for (const auto& name : DisturbanceRegistry::instance().names()) context.section_owners.emplace(name, "disturbance");
  check_kind(offer.controllers, context);
  check_kind(offer.disturbances, context);
  check_kind(offer.references, context);
  check_kind(offer.vessels, context);
}

// Recorded as the plugin's: what they make is called through the guard of core/user_code.hpp, and
// a fault there names the plugin.
template <class Factory>
void register_all(std::vector<Factory>& factories, const std::string& canonical) {
  for (auto& f : factories) Registry<Factory>::instance().add(std::move(f), "plugin '" + printable(canonical, 400) + "'");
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

  auto version_fn =
      reinterpret_cast<plugin_abi::VersionFunction>(find_function(library, canonical, plugin_abi::version_symbol, error));
  if (!version_fn) {
    if (direct_registrations > 0)
      error.fail(std::string("not a usvtrack plugin: no entry point ") + plugin_abi::version_symbol +
                 "; its USVTRACK_REGISTER_CONTROLLER (or _DISTURBANCE, _REFERENCE, _VESSEL) lines were compiled "
                 "without USVTRACK_BUILDING_PLUGIN: link the library to usvtrack::plugin (docs/PLUGINS.md)");
    error.fail(std::string("not a usvtrack plugin: no entry point ") + plugin_abi::version_symbol +
               " (a plugin links to usvtrack::plugin and registers with USVTRACK_REGISTER_CONTROLLER, "
               "USVTRACK_REGISTER_DISTURBANCE, ..., see docs/PLUGINS.md)");
  }
  const int version = version_fn();
  if (version != plugin_abi::version) {
    std::string built_with;
    if (auto fv = reinterpret_cast<plugin_abi::FrameworkVersionFunction>(
            find_function(library, canonical, plugin_abi::framework_version_symbol, error)))
      if (const char* v = fv()) built_with = std::string(" (usvtrack ") + printable(v) + ")";
    error.fail("built for plugin ABI version " + std::to_string(version) + built_with + ", but this usvtrack " +
               build::version + " loads ABI version " + std::to_string(plugin_abi::version) +
               "; rebuild the plugin against this installation");
  }
  if (direct_registrations > 0)
    error.fail("it registers factories at load time: some of its sources were compiled without "
               "USVTRACK_BUILDING_PLUGIN; link every one of its targets to usvtrack::plugin");

  // Every kind's entry point is looked up and checked before any of them is called.
  const auto controllers = entry_point<ControllerFactory>(library, canonical, plugin_abi::controllers_symbol, error);
  const auto disturbances = entry_point<DisturbanceFactory>(library, canonical, plugin_abi::disturbances_symbol, error);
  const auto references = entry_point<ReferenceFactory>(library, canonical, plugin_abi::references_symbol, error);
  const auto vessels = entry_point<VesselFactory>(library, canonical, plugin_abi::vessels_symbol, error);
  PluginOffer offer;
  collect(controllers, offer.controllers, error);
  collect(disturbances, offer.disturbances, error);
  collect(references, offer.references, error);
  collect(vessels, offer.vessels, error);
  check_offer(offer, error);
  // Nothing below throws a ConfigError: the plugin is accepted as a whole.
  register_all(offer.controllers, canonical);
  register_all(offer.disturbances, canonical);
  register_all(offer.references, canonical);
  register_all(offer.vessels, canonical);
  library.release();
  loaded.push_back(canonical);
}

}  // namespace

void load_plugins(const std::vector<std::string>& paths) {
  for (const auto& path : paths) load_plugin(path);
}

std::vector<std::string> loaded_plugins() { return loaded_paths(); }

}  // namespace usv
