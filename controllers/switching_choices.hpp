#pragma once
// The words of a sliding-mode law's switching function sw(s), as its `switching` key takes them:
// sat of eq. (53) or sign.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/notation.hpp"
#include "usvtrack/core/parameter_struct.hpp"

USVTRACK_API_BEGIN
namespace usv {

// A function, not a variable: factories declare their keys during static initialization.
inline const Choices<Switching>& switching_choices() {
  static const Choices<Switching> choices{{"sat", Switching::sat}, {"sign", Switching::sign}};
  return choices;
}

}  // namespace usv
USVTRACK_API_END
