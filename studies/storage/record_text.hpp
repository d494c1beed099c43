#pragma once
// The text of a record line (the journal's, and a study's fingerprint): a field escaped so that it
// holds no tab or line break, and the FNV-1a 64-bit hash that marks a line whole.
#include <cstdint>
#include <cstdio>
#include <string>

namespace usv::record_text {

inline constexpr std::uint64_t fnv1a_basis = 14695981039346656037ull;

inline std::uint64_t fnv1a_update(std::uint64_t h, const std::string& text) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

inline std::uint64_t fnv1a(const std::string& text) { return fnv1a_update(fnv1a_basis, text); }

// 16 lower-case hex digits.
inline std::string hex16(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

// A tab, newline, carriage return or backslash written \t, \n, \r, \\.
inline std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace usv::record_text
