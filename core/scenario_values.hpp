#pragma once
// The values of a scenario made by a program from parameter structs (core/parameter_struct.hpp)
// rather than from a config file: set(prefix, p) puts in p's fields as a config would write them
// (parameter_texts), and values() checks every one against the schema, as the config reader does,
// so that a struct holding a value out of range, or a key the schema does not know, is refused
// naming the key:
//
//   ScenarioValues v(schema);
//   v.set("vessel.", CybershipVesselParameters{}).set("reference.type", "epicycle").set("reference.", epicycle);
//   const ParameterValues values = v.values();  // the rest at their defaults
//
// The application's scenario_schema() (studies/setup/scenario.hpp) is the schema of a whole run;
// a program on the simulation library alone builds its own from the registries.
#include <map>
#include <string>
#include <type_traits>
#include <utility>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/parameters.hpp"

USVTRACK_API_BEGIN
namespace usv {

namespace detail {
template <class P, class = void>
struct is_parameter_struct : std::false_type {};
template <class P>
struct is_parameter_struct<P, std::void_t<decltype(std::declval<P&>().serialize(std::declval<SchemaArchive&>()))>>
    : std::true_type {};
}  // namespace detail

class ScenarioValues {
 public:
  explicit ScenarioValues(ParameterSchema schema) : schema_(std::move(schema)) {}

  // p's fields under prefix ("sinusoid.", "reference."), replacing what was set for those keys.
  template <class P, std::enable_if_t<detail::is_parameter_struct<P>::value, int> = 0>
  ScenarioValues& set(const std::string& prefix, const P& p) {
    for (auto& [key, text] : parameter_texts(p, prefix)) put(key, std::move(text), "the struct set at '" + printable(prefix) + "'");
    return *this;
  }
  // One key as a config writes it: a selector (reference.type = epicycle), or a key of a part
  // whose parameters are no struct.
  ScenarioValues& set(const std::string& key, std::string text);

  // Every key of the schema, checked: those set, and the defaults of the others. Throws
  // ConfigError naming the key, the value and what is allowed.
  ParameterValues values() const;

  const std::map<std::string, std::string>& texts() const { return texts_; }
  const ParameterSchema& schema() const { return schema_; }

 private:
  void put(const std::string& key, std::string text, std::string origin);
  ParameterSchema schema_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, std::string> origins_;  // where each key was set, for the messages
};

}  // namespace usv
USVTRACK_API_END
