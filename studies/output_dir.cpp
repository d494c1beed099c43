#include "studies/output_dir.hpp"

#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"

namespace usv {

void prepare_output_dir(const std::string& path, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw ConfigError("--out: an output directory is required");
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) throw ConfigError("--out '" + path + "' exists and is not a directory");
    if (!force && !fs::is_empty(path, ec))
      throw ConfigError("--out '" + path + "' exists and is not empty; use --force to write into it");
  } else {
    fs::create_directories(path, ec);
    if (ec) throw ConfigError("--out '" + path + "' cannot be created: " + ec.message());
  }
  // Probe that the directory is writable before any work starts.
  const fs::path probe = fs::path(path) / ".usvtrack-write-test";
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw ConfigError("--out '" + path + "' is not writable");
  std::fclose(f);
  fs::remove(probe, ec);
}

}  // namespace usv
