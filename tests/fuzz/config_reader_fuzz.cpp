// Fuzzes the config reader and the scenario's value loading: bytes as an INI file, then every
// value checked against the scenario schema. The only allowed outcomes are a checked set of
// values or a ConfigError; anything else (another exception, a crash, a sanitizer report) is a
// finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/setup/ini.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

namespace {

// A resolved set of values satisfies its schema: every typed accessor reads its key.
void read_every_value(const usv::ParameterSchema& schema, const usv::ParameterValues& values) {
  for (const auto& spec : schema.specs()) {
    if (!values.is_set(spec.key)) {
      if (!spec.optional) std::abort();  // a required key left unset
      continue;
    }
    switch (spec.kind) {
      case usv::ValueKind::real: (void)values.real(spec.key); break;
      case usv::ValueKind::integer: (void)values.integer(spec.key); break;
      case usv::ValueKind::boolean: (void)values.boolean(spec.key); break;
      case usv::ValueKind::vec3: (void)values.vec3(spec.key); break;
      case usv::ValueKind::choice:
      case usv::ValueKind::text: (void)values.text(spec.key); break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const usv::ParameterSchema schema = usv::scenario_schema();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const usv::IniContents ini = usv::parse_ini(text, "fuzz.ini");
    // As load_scenario_values does after reading the file.
    const usv::ParameterValues values = usv::ParameterValues::resolve(schema, ini.values, ini.origins);
    read_every_value(schema, values);
  } catch (const usv::ConfigError&) {
    // bad input, reported as such: the allowed outcome
  }
  return 0;
}
