#pragma once
// Two sets of checked values hold the same value for every key of a schema, compared as each key's
// kind reads it ("27/19" and 1.4210526315789473 are one real, "-pi/6" and its shortest digits one
// vector), so that values made from structs can be held against values written as config text.
#include <catch2/catch.hpp>

#include "usvtrack/core/parameters.hpp"

namespace usv::test {

inline void check_same_values(const ParameterSchema& schema, const ParameterValues& a, const ParameterValues& b) {
  for (const ParameterSpec& spec : schema.specs()) {
    INFO("key " << spec.key << ": '" << a.text(spec.key) << "' and '" << b.text(spec.key) << "'");
    REQUIRE(a.is_set(spec.key) == b.is_set(spec.key));
    if (!a.is_set(spec.key)) continue;
    switch (spec.kind) {
      case ValueKind::real: CHECK(a.real(spec.key) == b.real(spec.key)); break;
      case ValueKind::integer: CHECK(a.integer(spec.key) == b.integer(spec.key)); break;
      case ValueKind::boolean: CHECK(a.boolean(spec.key) == b.boolean(spec.key)); break;
      case ValueKind::vec3: CHECK(a.vec3(spec.key) == b.vec3(spec.key)); break;
      case ValueKind::choice:
      case ValueKind::text: CHECK(a.text(spec.key) == b.text(spec.key)); break;
    }
  }
}

}  // namespace usv::test
