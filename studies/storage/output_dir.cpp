#include "usvtrack/studies/storage/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

struct Held {
  fs::path folder;
  int fd = -1;     // the flock'ed DIR/.usvtrack, open for the life of the process
  fs::path aside;  // with --force: the previous contents, removed when the process ends
};

std::mutex state_mutex;
std::vector<fs::path> created;  // the topmost directory each call created
std::vector<Held> held;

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

// Empty, or holding nothing but the lock file.
bool empty_but_lock(const fs::path& p) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p, ec))
    if (e.path().filename() != output_lock_name) return false;
  return true;
}

bool written_by_usvtrack(const fs::path& p) {
  std::error_code ec;
  for (const char* name : {output_lock_name, "summary.json", "study.json", "journal", "REPORT.md", "claims.json"})
    if (fs::exists(p / name, ec)) return true;
  return false;
}

void remove_aside_folders() {
  const std::lock_guard<std::mutex> lock(state_mutex);
  std::error_code ec;
  for (auto& h : held)
    if (!h.aside.empty()) fs::remove_all(h.aside, ec);
}

// flock's DIR/.usvtrack (made if missing) and writes this process's pid into it.
int lock_folder(const fs::path& folder) {
  const fs::path file = folder / output_lock_name;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw ConfigError("--out '" + printable(folder.string(), 400) + "' is not writable");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    ::close(fd);
    const std::string pid = n > 0 ? trim(std::string(buffer, static_cast<std::size_t>(n))) : std::string("unknown");
    throw ConfigError("--out '" + printable(folder.string(), 400) + "' is being written by another usvtrack (pid " +
                      printable(pid) + "); allowed: another --out, or the same one once that process has ended");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::close(fd);
    throw ConfigError("--out '" + printable(folder.string(), 400) + "' is not writable");
  }
  return fd;
}

}  // namespace

void prepare_output_dir(const std::string& path, OutputMode mode) {
  std::error_code ec;
  if (path.empty()) throw ConfigError("--out: an output directory is required");
  const fs::path folder(path);
  bool replace = false;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec))
      throw ConfigError("--out '" + printable(path, 400) + "' exists and is not a directory");
    if (mode != OutputMode::resume && !empty_but_lock(folder)) {
      if (mode == OutputMode::fresh)
        throw ConfigError("--out '" + printable(path, 400) +
                          "' exists and is not empty; use --force to replace what a usvtrack command wrote there");
      if (!written_by_usvtrack(folder))
        throw ConfigError("--out '" + printable(path, 400) +
                          "' is not empty and holds no usvtrack output; --force replaces only what a usvtrack command "
                          "wrote; allowed: a new or empty folder");
      replace = true;
    }
  } else {
    fs::path top = fs::absolute(folder, ec);
    while (top.has_parent_path() && top.parent_path() != top && !fs::exists(top.parent_path(), ec))
      top = top.parent_path();
    fs::create_directories(folder, ec);
    if (ec) {
      remove_if_empty(top);
      throw ConfigError("--out '" + printable(path, 400) + "' cannot be created: " + ec.message());
    }
    const std::lock_guard<std::mutex> lock(state_mutex);
    created.push_back(top);
  }
  Held h;
  h.folder = folder;
  try {
    h.fd = lock_folder(folder);
  } catch (...) {
    discard_created_output_dirs();
    throw;
  }
  if (replace) {
    // The previous output goes aside as a whole, so that nothing of it is mixed with the new one.
    h.aside = folder / (".replaced-" + std::to_string(::getpid()));
    fs::create_directories(h.aside, ec);
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (e.path().filename() != output_lock_name && e.path() != h.aside) entries.push_back(e.path());
    for (const auto& e : entries) {
      fs::rename(e, h.aside / e.filename(), ec);
      if (ec) throw ConfigError("--out '" + printable(path, 400) + "': cannot move its previous output aside: " + ec.message());
    }
  }
  {
    const std::lock_guard<std::mutex> lock(state_mutex);
    static const bool registered = std::atexit(remove_aside_folders) == 0;
    (void)registered;
    held.push_back(h);
  }
}

void discard_created_output_dirs() {
  const std::lock_guard<std::mutex> lock(state_mutex);
  std::error_code ec;
  // What --force moved aside goes back: the command that would have replaced it did not run.
  for (auto& h : held) {
    if (h.aside.empty()) continue;
    for (const auto& e : fs::directory_iterator(h.aside, ec)) fs::rename(e.path(), h.folder / e.path().filename(), ec);
    fs::remove_all(h.aside, ec);
    h.aside.clear();
  }
  for (const auto& top : created) {
    // The lock file is the only file a folder this process made holds before anything runs.
    for (const auto& h : held) {
      const fs::path folder = fs::absolute(h.folder, ec);
      if (std::mismatch(top.begin(), top.end(), folder.begin(), folder.end()).first == top.end())
        fs::remove(folder / output_lock_name, ec);
    }
    remove_if_empty(top);
  }
  created.clear();
}

std::optional<std::string> output_dir_writer(const std::string& path) {
  const int fd = ::open((fs::path(path) / output_lock_name).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> writer;
  // A shared lock is refused while a writer holds its exclusive one (this process's own included:
  // flock locks belong to open files, not processes), and is dropped with the descriptor.
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    const std::string pid = n > 0 ? trim(std::string(buffer, static_cast<std::size_t>(n))) : std::string("unknown");
    if (pid != std::to_string(::getpid())) writer = pid;
  }
  ::close(fd);
  return writer;
}

void release_output_dirs() {
  const std::lock_guard<std::mutex> lock(state_mutex);
  std::error_code ec;
  for (auto& h : held) {
    if (!h.aside.empty()) fs::remove_all(h.aside, ec);
    if (h.fd >= 0) ::close(h.fd);  // the flock goes with the descriptor
  }
  held.clear();
  created.clear();
}

}  // namespace usv
