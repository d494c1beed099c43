// Fuzzes the JSON reader, which reads user files through `usvtrack run --from SUMMARY`. The only
// allowed outcomes are a document or a ConfigError; anything else (another exception, a crash, a
// sanitizer report, a deep recursion) is a finding. A document is walked to its leaves.
#include <cstddef>
#include <cstdint>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"

namespace {
std::size_t walk(const usv::JsonValue& v) {
  std::size_t n = 1;
  if (v.is_array())
    for (const auto& item : v.items()) n += walk(item);
  if (v.is_object())
    for (const auto& [key, member] : v.members()) n += key.size() + walk(member);
  return n;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)walk(usv::parse_json(text, "fuzz.json"));
  } catch (const usv::ConfigError&) {
    // bad input, reported as such: the allowed outcome
  }
  return 0;
}
