#pragma once
// A fact a part of the loop reports about how it ran, for the run's summary: a name and a value
// (a word or a number), about the host (it may differ between machines that run the same
// scenario, such as the instruction set a kernel dispatches to) or about the realisation (what
// this run's values made of the part, such as the number of components a sea has).
#include <string>
#include <variant>
#include <vector>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct Diagnostic {
  enum class About { host, realisation };
  About about = About::realisation;
  std::string name;  // a key of summary.json: lower case words joined by '_', named for the part
  std::variant<std::string, double> value;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace usv
USVTRACK_API_END
