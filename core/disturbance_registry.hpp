#pragma once
// Disturbance models register themselves by name, like controllers. The scenario's
// "disturbance.type" picks one; its parameters live under the section of the same name.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/macros.hpp"
#include "usvtrack/core/parameters.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct DisturbanceFactory {
  std::string name;
  std::string summary;
  std::vector<ParameterSpec> parameters;  // keys relative to the section
  std::function<std::unique_ptr<Disturbance>(const ParameterView&)> create;
};

class DisturbanceRegistry {
 public:
  static DisturbanceRegistry& instance();
  void add(DisturbanceFactory factory);  // throws std::invalid_argument on duplicates
  const DisturbanceFactory* find(const std::string& name) const;
  std::vector<std::string> names() const;
  std::vector<ParameterSpec> all_parameter_specs() const;  // keys prefixed "name."

 private:
  std::vector<DisturbanceFactory> factories_;
};

namespace detail {
bool register_disturbance(DisturbanceFactory (*make)());
}

}  // namespace usv
USVTRACK_API_END

#define USVTRACK_REGISTER_DISTURBANCE(factory_function)                               \
  namespace {                                                                         \
  [[maybe_unused]] const bool USVTRACK_CONCAT(usvtrack_disturbance_, __LINE__) =      \
      ::usv::detail::register_disturbance(&factory_function);                         \
  }
