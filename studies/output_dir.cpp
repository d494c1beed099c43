#include "studies/output_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/errors.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

std::mutex created_mutex;
std::vector<fs::path> created;  // the topmost directory each call created

// True when the tree under p holds directories only.
bool holds_no_file(const fs::path& p) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
    if (!it->is_directory(ec)) return false;
  return !ec;
}

void remove_if_empty(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(p, ec)) && holds_no_file(p)) fs::remove_all(p, ec);
}

}  // namespace

void prepare_output_dir(const std::string& path, bool force) {
  std::error_code ec;
  if (path.empty()) throw ConfigError("--out: an output directory is required");
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) throw ConfigError("--out '" + path + "' exists and is not a directory");
    if (!force && !fs::is_empty(path, ec))
      throw ConfigError("--out '" + path + "' exists and is not empty; use --force to write into it");
  } else {
    fs::path top = fs::absolute(path, ec);
    while (top.has_parent_path() && top.parent_path() != top && !fs::exists(top.parent_path(), ec))
      top = top.parent_path();
    fs::create_directories(path, ec);
    if (ec) {
      remove_if_empty(top);
      throw ConfigError("--out '" + path + "' cannot be created: " + ec.message());
    }
    const std::lock_guard<std::mutex> lock(created_mutex);
    created.push_back(top);
  }
  // Probe that the directory is writable before any work starts.
  const fs::path probe = fs::path(path) / ".usvtrack-write-test";
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) {
    discard_created_output_dirs();
    throw ConfigError("--out '" + path + "' is not writable");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

void discard_created_output_dirs() {
  const std::lock_guard<std::mutex> lock(created_mutex);
  for (const auto& p : created) remove_if_empty(p);
  created.clear();
}

}  // namespace usv
