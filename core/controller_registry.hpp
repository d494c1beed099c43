#pragma once
// Controllers register themselves by name; the CLI and studies create them from the registry.
//
// A controller is one source file ending in
//     USVTRACK_REGISTER_CONTROLLER(my_factory_function)
// where my_factory_function() returns a ControllerFactory. The same line serves two builds:
// - in-tree (linked into libusvtrack), it adds the factory to the registry at static
//   initialization;
// - in a plugin (compiled with USVTRACK_BUILDING_PLUGIN, which the CMake target
//   usvtrack::plugin sets), it only records the factory function in a list private to the
//   plugin. The loader (studies/setup/plugin_loader.hpp) checks the plugin's ABI version first and
//   then collects the list through the entry points of core/plugin_abi.hpp, so a plugin built
//   for another framework version never reaches the registry.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/controller.hpp"
#include "usvtrack/core/macros.hpp"
#include "usvtrack/core/parameters.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct ControllerFactory {
  std::string name;     // registered name, also the config section of its parameters
  std::string summary;  // one line, with the paper's equation numbers
  std::vector<ParameterSpec> parameters;  // keys relative to the section ("alpha")
  std::function<std::unique_ptr<Controller>(const ControllerSetup&, const ParameterView&)> create;
};

class ControllerRegistry {
 public:
  static ControllerRegistry& instance();

  // Throws std::invalid_argument on an empty or duplicate name.
  void add(ControllerFactory factory);
  const ControllerFactory* find(const std::string& name) const;
  std::vector<std::string> names() const;
  // The parameter specs of every registered controller, keys prefixed "name.".
  std::vector<ParameterSpec> all_parameter_specs() const;

 private:
  std::vector<ControllerFactory> factories_;
};

// Creates a controller from a registered name and checked values ("name.key").
std::unique_ptr<Controller> make_controller(const std::string& name, const ControllerSetup& setup,
                                            const ParameterValues& values);

namespace detail {
bool register_controller(ControllerFactory (*make)());

// While one is alive, direct registrations (static initializers of a library being dlopen'ed
// that was compiled without USVTRACK_BUILDING_PLUGIN) are counted and dropped instead of
// reaching the registry: a library is only trusted after its ABI check.
class DirectRegistrationBarrier {
 public:
  DirectRegistrationBarrier();
  ~DirectRegistrationBarrier();
  DirectRegistrationBarrier(const DirectRegistrationBarrier&) = delete;
  DirectRegistrationBarrier& operator=(const DirectRegistrationBarrier&) = delete;
  int dropped() const;
};
}  // namespace detail

}  // namespace usv
USVTRACK_API_END

#if defined(USVTRACK_BUILDING_PLUGIN)

#include "usvtrack/core/plugin_abi.hpp"
#include "usvtrack/build_info.hpp"

namespace usv::plugin_detail {
// The plugin's own list, filled at dlopen time. Hidden, so that every plugin keeps its own.
[[gnu::visibility("hidden")]] inline std::vector<ControllerFactory (*)()>& recorded_controllers() {
  static std::vector<ControllerFactory (*)()> list;
  return list;
}
[[gnu::visibility("hidden")]] inline bool record_controller(ControllerFactory (*make)()) {
  recorded_controllers().push_back(make);
  return true;
}
}  // namespace usv::plugin_detail

// The entry points of core/plugin_abi.hpp. Inline (every source of a plugin may include this
// header) and marked used, so they are emitted and exported without further declarations.
extern "C" {
[[gnu::visibility("default"), gnu::used]] inline int usvtrack_plugin_abi_version() {
  return USVTRACK_PLUGIN_ABI_VERSION;
}
[[gnu::visibility("default"), gnu::used]] inline const char* usvtrack_plugin_framework_version() {
  return ::usv::build::version;
}
[[gnu::visibility("default"), gnu::used]] inline void usvtrack_plugin_controllers(
    std::vector<::usv::ControllerFactory>* out) {
  for (auto make : ::usv::plugin_detail::recorded_controllers()) out->push_back(make());
}
}

#define USVTRACK_REGISTER_CONTROLLER(factory_function)                               \
  namespace {                                                                        \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_registered_, __LINE__) =      \
      ::usv::plugin_detail::record_controller(&factory_function);                    \
  }

#else

#define USVTRACK_REGISTER_CONTROLLER(factory_function)                               \
  namespace {                                                                        \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_registered_, __LINE__) =      \
      ::usv::detail::register_controller(&factory_function);                         \
  }

#endif
