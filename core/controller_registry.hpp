#pragma once
// Controllers register themselves by name; the CLI and studies create them from the registry.
//
// In-tree, a controller is one source file ending in
//     USVTRACK_REGISTER_CONTROLLER(my_factory_function)
// where my_factory_function() returns a ControllerFactory.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/controller.hpp"
#include "core/macros.hpp"
#include "core/parameters.hpp"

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
}

}  // namespace usv

#define USVTRACK_REGISTER_CONTROLLER(factory_function)                               \
  namespace {                                                                        \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_registered_, __LINE__) =      \
      ::usv::detail::register_controller(&factory_function);                         \
  }
