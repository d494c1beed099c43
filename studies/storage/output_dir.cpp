#include "usvtrack/studies/storage/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"

namespace usv {

namespace {

namespace fs = std::filesystem;

struct Held {
  fs::path folder;
  int fd = -1;          // the flock'ed DIR/.usvtrack, open for the life of the command; -1: adopted
  fs::path aside;       // with --force: the previous contents, until committed or put back
  fs::path created;     // the topmost directory prepare_output_dir created for it, or empty
  dev_t device = 0;     // the folder's identity when it was prepared
  ino_t inode = 0;
};

std::recursive_mutex state_mutex;
std::vector<Held> held;
std::vector<std::string> put_back_folders;  // every folder whose previous output came back

const char* const aside_prefix = ".replaced-";

bool is_aside_name(const std::string& name) { return name.rfind(aside_prefix, 0) == 0; }

fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  return a.has_filename() || a == a.root_path() ? a : a.parent_path();
}

bool inside(const fs::path& p, const fs::path& folder) {
  const fs::path a = normal(p), f = normal(folder);
  return std::mismatch(f.begin(), f.end(), a.begin(), a.end()).first == f.end();
}

std::string shown(const fs::path& p) { return "'" + printable(p.string(), 400) + "'"; }

// Holds nothing but the lock, the records and empty folders.
bool holds_only_bookkeeping(const fs::path& p) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) continue;
    if (!is_bookkeeping_name(it->path().filename().string())) return false;
  }
  return !ec;
}

// Empty, or holding nothing but the lock and the records.
bool empty_but_bookkeeping(const fs::path& p) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p, ec))
    if (!is_bookkeeping_name(e.path().filename().string())) return false;
  return true;
}

std::string listing(const std::vector<std::string>& names) {
  std::string text;
  const std::size_t shown = std::min<std::size_t>(names.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) text += (i ? ", " : "") + printable(names[i], 200);
  if (names.size() > shown) text += " and " + std::to_string(names.size() - shown) + " more";
  return text;
}

bool holds_unfinished_replacement(const fs::path& folder) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (is_aside_name(e.path().filename().string()) && e.is_directory(ec)) return true;
  return false;
}

// flock's DIR/.usvtrack (made if missing) and writes this process's pid into it.
int lock_folder(const fs::path& folder) {
  const fs::path file = folder / output_lock_name;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw ConfigError("--out " + shown(folder) + " is not writable");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buffer[32] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    ::close(fd);
    const std::string pid = n > 0 ? trim(std::string(buffer, static_cast<std::size_t>(n))) : std::string("unknown");
    throw ConfigError("--out " + shown(folder) + " is being written by another usvtrack (pid " + printable(pid) +
                      "); allowed: another --out, or the same one once that process has ended");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::close(fd);
    throw ConfigError("--out " + shown(folder) + " is not writable");
  }
  return fd;
}

// A folder inside one another usvtrack is writing is that one's too.
void refuse_inside_locked(const fs::path& folder) {
  const fs::path f = normal(folder);
  for (fs::path a = f.parent_path(); !a.empty(); a = a.parent_path()) {
    const std::string pid = folder_lock_holder(a);
    if (!pid.empty())
      throw ConfigError("--out " + shown(folder) + " is inside " + shown(a) + ", which another usvtrack (pid " + pid +
                        ") is writing; allowed: a folder outside it, or this one once that process has ended");
    if (a == a.root_path()) break;
  }
}

[[noreturn]] void refuse_not_empty(const fs::path& folder) {
  throw ConfigError("--out " + shown(folder) +
                    " exists and is not empty; use --force to replace what a usvtrack command wrote there");
}

void refuse_foreign(const fs::path& folder, const FolderAccount& account) {
  if (!account.locked.empty())
    throw ConfigError("--out " + shown(folder) + " holds a folder another usvtrack is writing: " + listing(account.locked) +
                      "; allowed: this folder once that process has ended, or another --out");
  if (account.foreign.empty()) return;
  std::error_code ec;
  const bool old = fs::exists(folder / output_lock_name, ec) && !fs::exists(folder / output_record_name, ec);
  throw ConfigError("--out " + shown(folder) + " holds what usvtrack did not write: " + listing(account.foreign) +
                    "; --force replaces exactly what usvtrack wrote and nothing else" +
                    (old ? " (an output of a usvtrack older than its records, .usvtrack-files, is not told apart: "
                           "remove it by hand)"
                         : "") +
                    "; allowed: move those out of the folder, or another --out");
}

// Removes what the tool wrote in folder (its records say so) and puts back what aside holds.
// Entries of others stay; an entry of aside whose name one of them took stays in aside. Returns
// the names left in aside.
std::vector<std::string> put_back(const fs::path& folder, const fs::path& aside) {
  std::error_code ec;
  const FolderAccount account = account_folder(folder);
  for (const auto& name : account.tool_entries)
    if (!is_aside_name(name)) fs::remove_all(folder / name, ec);
  for (const char* name : {output_record_name, ".usvtrack-files.tmp"}) fs::remove(folder / name, ec);
  std::vector<std::string> left;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(aside, ec)) entries.push_back(e.path());
  for (const auto& e : entries) {
    const fs::path target = folder / e.filename();
    if (e.filename() == output_lock_name) {
      fs::remove(e, ec);
      continue;
    }
    std::error_code exists_ec;
    if (fs::exists(fs::symlink_status(target, exists_ec))) {
      left.push_back(e.filename().string());
      continue;
    }
    fs::rename(e, target, ec);
    if (ec) left.push_back(e.filename().string());
  }
  if (left.empty()) fs::remove_all(aside, ec);
  return left;
}

// A replacement left unfinished by a process that died (its DIR/.replaced-PID is there and the
// folder's lock, which this process now holds, was free): its previous output comes back.
void recover_unfinished_replacements(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> asides;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (is_aside_name(e.path().filename().string()) && e.is_directory(ec)) asides.push_back(e.path());
  for (const auto& aside : asides) {
    const std::vector<std::string> left = put_back(folder, aside);
    std::cerr << "usvtrack: note: " << shown(folder) << ": the replacement begun by process "
              << printable(aside.filename().string().substr(std::strlen(aside_prefix)))
              << " did not finish; its previous output is back"
              << (left.empty() ? std::string()
                               : " (but for " + listing(left) + ", whose names are taken: they are in " + shown(aside) + ")")
              << "\n";
  }
}

void roll_back_at_exit() { roll_back_output_dirs(); }

// Registered at start, after the state above is made, so that it runs after every exit handler
// registered later (the one that reports user code ending the process, studies/execution/user_exit.hpp,
// runs first and ends the process itself) and before that state is destroyed.
const bool roll_back_registered = std::atexit(roll_back_at_exit) == 0;

void close_lock(Held& h) {
  if (h.fd >= 0) ::close(h.fd);  // the flock goes with the descriptor
  h.fd = -1;
}

Held* held_for(const fs::path& p) {
  Held* best = nullptr;
  for (auto& h : held)
    if (inside(p, h.folder) && (!best || normal(h.folder).string().size() > normal(best->folder).string().size())) best = &h;
  return best;
}

void commit(Held& h) {
  if (h.aside.empty()) return;
  const OutputWriteScope writing(h.aside.string());  // a process ending at once puts it back instead
  std::error_code ec;
  fs::remove_all(h.aside, ec);
  h.aside.clear();
}

}  // namespace

void prepare_output_dir(const std::string& path, OutputMode mode) {
  std::error_code ec;
  if (path.empty()) throw ConfigError("--out: an output directory is required");
  const fs::path folder(path);
  refuse_inside_locked(folder);
  fs::path created;
  if (fs::exists(fs::symlink_status(folder, ec)) || fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec))
      throw ConfigError("--out " + shown(folder) + " exists and is not a directory");
    // Checked before the lock is taken, so that a folder of other files is not touched at all.
    if (const std::string pid = folder_lock_holder(folder); !pid.empty())
      throw ConfigError("--out " + shown(folder) + " is being written by another usvtrack (pid " + pid +
                        "); allowed: another --out, or the same one once that process has ended");
    if (mode == OutputMode::replace) refuse_foreign(folder, account_folder(folder));
    if (mode == OutputMode::fresh && !empty_but_bookkeeping(folder) && !holds_unfinished_replacement(folder))
      refuse_not_empty(folder);
  } else {
    fs::path top = fs::absolute(folder, ec);
    while (top.has_parent_path() && top.parent_path() != top && !fs::exists(top.parent_path(), ec))
      top = top.parent_path();
    fs::create_directories(folder, ec);
    if (ec) {
      if (fs::is_directory(top, ec) && holds_only_bookkeeping(top)) fs::remove_all(top, ec);
      throw ConfigError("--out " + shown(folder) + " cannot be created: " + ec.message());
    }
    created = top;
  }
  Held h;
  h.folder = folder;
  h.created = created;
  try {
    h.fd = lock_folder(folder);
  } catch (...) {
    if (!created.empty() && holds_only_bookkeeping(created)) fs::remove_all(created, ec);
    throw;
  }
  struct stat st {};
  if (::stat(folder.c_str(), &st) == 0) {
    h.device = st.st_dev;
    h.inode = st.st_ino;
  }
  {
    const std::lock_guard<std::recursive_mutex> lock(state_mutex);
    held.push_back(h);
  }
  add_output_root(folder);
  // From here on a refusal goes through roll_back_output_dirs, which undoes what this call did.
  recover_unfinished_replacements(folder);
  if (mode == OutputMode::resume) {
    const FolderAccount account = account_folder(folder);
    if (!account.locked.empty())
      throw ConfigError("--out " + shown(folder) + " holds a folder another usvtrack is writing: " + listing(account.locked) +
                        "; allowed: resume once that process has ended");
    return;
  }
  if (empty_but_bookkeeping(folder)) return;
  if (mode == OutputMode::fresh) refuse_not_empty(folder);
  refuse_foreign(folder, account_folder(folder));  // again, now that no one else can write it
  // The previous output goes aside as a whole, so that nothing of it is mixed with the new one.
  const fs::path aside = folder / (aside_prefix + std::to_string(::getpid()));
  fs::create_directories(aside, ec);
  if (ec) throw IoError("--out " + shown(folder) + ": cannot make " + shown(aside) + ": " + ec.message());
  {
    const std::lock_guard<std::recursive_mutex> lock(state_mutex);
    held.back().aside = aside;
  }
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().filename() != output_lock_name && e.path() != aside) entries.push_back(e.path());
  for (const auto& e : entries) {
    fs::rename(e, aside / e.filename(), ec);
    if (ec) throw IoError("--out " + shown(folder) + ": cannot move its previous output aside: " + ec.message());
  }
}

void commit_output_dirs() {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  for (auto& h : held) commit(h);
}

void commit_output_dir_holding(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  if (Held* h = held_for(path)) commit(*h);
}

std::vector<std::string> roll_back_output_dirs() {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  std::error_code ec;
  std::vector<std::string> restored;
  for (auto& h : held) {
    if (h.fd < 0) continue;  // adopted: another process prepared it
    if (!h.aside.empty()) {
      const std::vector<std::string> left = put_back(h.folder, h.aside);
      if (!left.empty())
        std::cerr << "usvtrack: " << shown(h.folder) << ": " << listing(left) << " of the previous output could not "
                  << "be put back (the names are taken); they are in " << shown(h.aside) << "\n";
      restored.push_back(h.folder.string());
      put_back_folders.push_back(h.folder.string());
      h.aside.clear();
    }
    if (!fs::is_directory(h.folder, ec) || !holds_only_bookkeeping(h.folder)) continue;
    if (!h.created.empty() && inside(h.folder, h.created) && holds_only_bookkeeping(h.created)) {
      fs::remove_all(h.created, ec);
    } else {
      for (const char* name : {output_lock_name, output_record_name}) fs::remove(h.folder / name, ec);
    }
  }
  return restored;
}

std::vector<std::string> output_dirs_put_back() {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  return put_back_folders;
}

bool replacing_output_dir(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  for (const auto& h : held)
    if (normal(h.folder) == normal(path)) return !h.aside.empty();
  return false;
}

void release_output_dirs() {
  roll_back_output_dirs();  // nothing, after a commit or a roll-back
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  for (auto& h : held) {
    close_lock(h);
    remove_output_root(h.folder);
  }
  held.clear();
}

void adopt_output_dir(const std::string& path) {
  if (path.empty()) return;
  Held h;
  h.folder = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    h.device = st.st_dev;
    h.inode = st.st_ino;
  }
  {
    const std::lock_guard<std::recursive_mutex> lock(state_mutex);
    for (const auto& other : held)
      if (normal(other.folder) == normal(path)) return;
    held.push_back(h);
  }
  add_output_root(path);
}

std::string output_dir_gone(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(state_mutex);
  const Held* h = held_for(path);
  if (!h || (h->device == 0 && h->inode == 0)) return "";
  struct stat st {};
  const bool same = ::stat(h->folder.c_str(), &st) == 0 && st.st_dev == h->device && st.st_ino == h->inode;
  struct stat lock_st {};
  const bool lock_gone = h->fd >= 0 && ::fstat(h->fd, &lock_st) == 0 && lock_st.st_nlink == 0;
  if (same && !lock_gone) return "";
  return shown(h->folder) + " was deleted or moved while the command wrote into it";
}

void make_output_subfolder(const std::string& root, const std::string& relative) {
  const OutputWriteScope writing((fs::path(root) / relative).string());
  const std::string gone = output_dir_gone(root);
  if (!gone.empty()) throw IoError(gone);
  // Component by component from the root's descriptor: a root deleted meanwhile is not made again.
  int fd = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open the output folder " + shown(root) + ": " + std::strerror(errno));
  fs::path made = root;
  bool new_leaf = false;
  for (const auto& part : fs::path(relative).lexically_normal()) {
    const std::string name = part.string();
    if (name.empty() || name == ".") continue;
    if (name == "..") {
      ::close(fd);
      throw IoError("run folder " + shown(relative) + " leaves its output folder");
    }
    new_leaf = ::mkdirat(fd, name.c_str(), 0755) == 0;
    if (!new_leaf && errno != EEXIST) {
      const int error = errno;
      ::close(fd);
      throw IoError("cannot create " + shown(made / name) + ": " + std::strerror(error) +
                    (error == ENOENT ? " (the output folder was deleted or moved)" : ""));
    }
    const int next = ::openat(fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
    const int error = errno;
    ::close(fd);
    if (next < 0) throw IoError("cannot open " + shown(made / name) + ": " + std::strerror(error));
    fd = next;
    made /= name;
  }
  ::close(fd);
  if (new_leaf) start_record(made);  // the folder is the tool's before its first file
}

}  // namespace usv
