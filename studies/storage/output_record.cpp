#include "usvtrack/studies/storage/output_record.hpp"

#include <fcntl.h>
#include <fnmatch.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"
#include "usvtrack/studies/storage/json_reader.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"

namespace usv {

namespace fs = std::filesystem;

namespace {

enum class Kind { whole, appended, pending };

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::whole: return "whole";
    case Kind::appended: return "appended";
    case Kind::pending: return "pending";
  }
  return "whole";
}

std::optional<Kind> kind_named(const std::string& word) {
  for (Kind k : {Kind::whole, Kind::appended, Kind::pending})
    if (word == kind_name(k)) return k;
  return std::nullopt;
}

struct Entry {
  Kind kind = Kind::whole;
  std::uintmax_t bytes = 0;
  std::string mtime_ns;
  std::string sha256;
};

struct Record {
  std::map<std::string, Entry> entries;
  bool exists = false;
  bool damaged = false;
};

std::mutex roots_mutex;
std::vector<fs::path> roots;  // absolute, lexically normal

// One writer per record at a time within the process (a study's threads write different folders,
// its main thread the study folder's own).
std::mutex record_mutex;

fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  if (a.has_filename() || a == a.root_path()) return a;
  return a.parent_path();  // "dir/" -> "dir"
}

bool starts_with(const fs::path& p, const fs::path& prefix) {
  auto [a, b] = std::mismatch(prefix.begin(), prefix.end(), p.begin(), p.end());
  return a == prefix.end();
}

bool is_root(const fs::path& folder) {
  const fs::path f = normal(folder);
  const std::lock_guard<std::mutex> lock(roots_mutex);
  return std::find(roots.begin(), roots.end(), f) != roots.end();
}

bool inside_root(const fs::path& folder) {
  const fs::path f = normal(folder);
  const std::lock_guard<std::mutex> lock(roots_mutex);
  for (const auto& r : roots)
    if (starts_with(f, r)) return true;
  return false;
}

std::string mtime_of(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return "";
  return std::to_string(static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec);
}

std::string read_small_file(const fs::path& file, bool& ok) {
  ok = false;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  std::string text;
  std::array<char, 1 << 14> buffer;
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      return {};
    }
    if (n == 0) break;
    text.append(buffer.data(), static_cast<std::size_t>(n));
    if (text.size() > (64u << 20)) break;  // no record of a real folder is this large
  }
  ::close(fd);
  ok = true;
  return text;
}

Record read_record(const fs::path& folder) {
  Record record;
  bool ok = false;
  const std::string text = read_small_file(folder / output_record_name, ok);
  if (!ok) return record;
  record.exists = true;
  try {
    const JsonValue json = parse_json(text, (folder / output_record_name).string());
    const JsonValue* version = json.find("usvtrack_files");
    const JsonValue* list = json.find("entries");
    if (!version || !version->is_number() || version->number() != 1 || !list || !list->is_array()) {
      record.damaged = true;
      return record;
    }
    for (const auto& item : list->items()) {
      const JsonValue* name = item.find("name");
      const JsonValue* kind = item.find("kind");
      if (!name || name->kind() != JsonValue::Kind::string || !kind || kind->kind() != JsonValue::Kind::string) {
        record.damaged = true;
        continue;
      }
      const auto k = kind_named(kind->string());
      if (!k) {
        record.damaged = true;
        continue;
      }
      Entry e;
      e.kind = *k;
      if (const auto bytes = item.optional_number("bytes")) e.bytes = static_cast<std::uintmax_t>(*bytes);
      if (const JsonValue* m = item.find("mtime_ns"); m && m->kind() == JsonValue::Kind::string) e.mtime_ns = m->string();
      if (const JsonValue* s = item.find("sha256"); s && s->kind() == JsonValue::Kind::string) e.sha256 = s->string();
      record.entries[name->string()] = e;
    }
  } catch (const std::exception&) {
    record.damaged = true;
  }
  return record;
}

void write_record(const fs::path& folder, const Record& record) {
  std::ostringstream text;
  JsonWriter j(text);
  j.begin_object();
  j.key("usvtrack_files").value(1);
  j.key("entries").begin_array();
  for (const auto& [name, e] : record.entries) {
    j.begin_object();
    j.key("name").value(name);
    j.key("kind").value(kind_name(e.kind));
    if (e.kind == Kind::whole) {
      j.key("bytes").value(static_cast<double>(e.bytes));
      j.key("mtime_ns").value(e.mtime_ns);
      j.key("sha256").value(e.sha256);
    }
    j.end_object();
  }
  j.end_array();
  j.end_object();
  text << "\n";
  const std::string bytes = text.str();
  const fs::path path = folder / output_record_name;
  const fs::path tmp = folder / (std::string(output_record_name) + ".tmp");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw IoError("cannot write '" + printable(tmp.string(), 400) + "': " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw IoError("writing '" + printable(tmp.string(), 400) + "' failed: " + std::strerror(error));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + printable(path.string(), 400) + "': " + std::strerror(error));
  }
}

template <class Change>
void change_record(const fs::path& folder, Change&& change) {
  if (!inside_root(folder)) return;
  const OutputWriteScope writing((folder / output_record_name).string());
  const std::lock_guard<std::mutex> lock(record_mutex);
  Record record = read_record(folder);
  change(record);
  write_record(folder, record);
}

fs::path folder_of(const fs::path& file) {
  const fs::path parent = file.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

std::string digest_of(const fs::path& file) {
  try {
    return file_checksum(file.string()).sha256;
  } catch (const std::exception&) {
    return "";
  }
}

bool is_pattern(const std::string& name) { return name.find_first_of("*?[") != std::string::npos; }

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Walks folder; returns whether everything in it is the tool's. Names what is not, by path
// relative to the walk's start (prefix).
bool account(const fs::path& folder, const std::string& prefix, FolderAccount& out, bool top) {
  const Record record = read_record(folder);
  bool all_tool = true;
  std::error_code ec;
  std::vector<fs::directory_entry> items;
  for (const auto& e : fs::directory_iterator(folder, ec)) items.push_back(e);
  if (ec) {
    out.foreign.push_back((prefix.empty() ? std::string(".") : prefix) + " (cannot be listed: " + ec.message() + ")");
    return false;
  }
  std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.path() < b.path(); });
  for (const auto& e : items) {
    const std::string name = e.path().filename().string();
    const std::string rel = prefix + name;
    bool tool = false;
    auto listed = record.entries.find(name);
    if (listed == record.entries.end())
      for (auto p = record.entries.begin(); p != record.entries.end(); ++p)
        if (p->second.kind == Kind::pending && is_pattern(p->first) && ::fnmatch(p->first.c_str(), name.c_str(), 0) == 0) {
          listed = p;
          break;
        }
    const fs::file_status st = e.symlink_status(ec);
    if (is_bookkeeping_name(name)) {
      tool = true;
    } else if (ends_with(name, ".tmp") && record.entries.count(name.substr(0, name.size() - 4)) &&
               fs::is_regular_file(st)) {
      tool = true;  // the temporary of a file the tool was writing when it was stopped
    } else if (fs::is_directory(st)) {
      if (listed != record.entries.end() && is_pattern(listed->first)) {
        tool = true;
      } else if (const std::string pid = folder_lock_holder(e.path()); !pid.empty()) {
        out.locked.push_back(rel + " (being written by usvtrack pid " + pid + ")");
      } else {
        FolderAccount inner;
        const bool inner_tool = account(e.path(), rel + "/", inner, false);
        const bool has_own_record = fs::exists(e.path() / output_record_name, ec);
        const bool empty = fs::is_empty(e.path(), ec);
        out.locked.insert(out.locked.end(), inner.locked.begin(), inner.locked.end());
        if (inner_tool && (!empty || has_own_record || listed != record.entries.end())) {
          tool = true;
        } else if (empty) {
          out.foreign.push_back(rel + "/ (an empty folder usvtrack did not make)");
        } else {
          out.foreign.insert(out.foreign.end(), inner.foreign.begin(), inner.foreign.end());
        }
      }
    } else if (fs::is_regular_file(st)) {
      if (listed == record.entries.end()) {
        out.foreign.push_back(rel + (record.damaged ? " (its folder's record .usvtrack-files is damaged)"
                                                    : " (not written by usvtrack)"));
      } else if (listed->second.kind == Kind::whole) {
        const Entry& w = listed->second;
        std::error_code size_ec;
        const std::uintmax_t size = fs::file_size(e.path(), size_ec);
        const bool same_stamp = !size_ec && size == w.bytes && mtime_of(e.path()) == w.mtime_ns;
        tool = same_stamp || (!size_ec && size == w.bytes && digest_of(e.path()) == w.sha256);
        if (!tool) out.foreign.push_back(rel + " (changed since usvtrack wrote it)");
      } else {
        tool = true;  // appended or pending
      }
    } else {
      out.foreign.push_back(rel + " (a link or special file usvtrack did not make)");
    }
    if (!tool) all_tool = false;
    if (tool && top && !is_bookkeeping_name(name)) out.tool_entries.push_back(name);
  }
  return all_tool && out.locked.empty();
}

}  // namespace

bool is_bookkeeping_name(const std::string& name) {
  return name == output_lock_name || name == output_record_name || name == std::string(output_record_name) + ".tmp" ||
         name.rfind(".replaced-", 0) == 0;
}

void add_output_root(const fs::path& root) {
  const fs::path r = normal(root);
  const std::lock_guard<std::mutex> lock(roots_mutex);
  if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
}

void remove_output_root(const fs::path& root) {
  const fs::path r = normal(root);
  const std::lock_guard<std::mutex> lock(roots_mutex);
  roots.erase(std::remove(roots.begin(), roots.end(), r), roots.end());
}

void clear_output_roots() {
  const std::lock_guard<std::mutex> lock(roots_mutex);
  roots.clear();
}

void record_pending_file(const fs::path& file) {
  change_record(folder_of(file), [&](Record& r) {
    auto& e = r.entries[file.filename().string()];
    if (e.kind != Kind::whole || e.sha256.empty()) e = Entry{Kind::pending, 0, "", ""};
    else e.kind = Kind::pending;  // the previous version stays the tool's while the new one is written
  });
}

void record_whole_file(const fs::path& file, std::uintmax_t bytes, const std::string& sha256) {
  const std::string mtime = mtime_of(file);
  change_record(folder_of(file), [&](Record& r) { r.entries[file.filename().string()] = Entry{Kind::whole, bytes, mtime, sha256}; });
}

void record_appended_file(const fs::path& file) {
  change_record(folder_of(file), [&](Record& r) { r.entries[file.filename().string()] = Entry{Kind::appended, 0, "", ""}; });
}

void start_record(const fs::path& folder) {
  change_record(folder, [](Record&) {});
}

void record_child_outputs(const fs::path& folder, const std::string& pattern) {
  change_record(folder, [&](Record& r) { r.entries[pattern] = Entry{Kind::pending, 0, "", ""}; });
}

void record_child_outputs_done(const fs::path& folder, const std::string& pattern) {
  if (!inside_root(folder)) return;
  std::error_code ec;
  std::vector<std::pair<std::string, FileChecksum>> files;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (is_bookkeeping_name(name) || !e.is_regular_file(ec) || ::fnmatch(pattern.c_str(), name.c_str(), 0) != 0) continue;
    try {
      files.emplace_back(name, file_checksum(e.path().string()));
    } catch (const std::exception&) {
    }
  }
  change_record(folder, [&](Record& r) {
    r.entries.erase(pattern);
    for (const auto& [name, sum] : files) r.entries[name] = Entry{Kind::whole, sum.bytes, mtime_of(folder / name), sum.sha256};
  });
}

FolderAccount account_folder(const fs::path& folder) {
  FolderAccount out;
  account(folder, "", out, true);
  return out;
}

std::vector<std::string> check_recorded_folder(const fs::path& folder, const std::vector<std::string>& required) {
  std::vector<std::string> problems;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return {"the folder is missing"};
  const Record record = read_record(folder);
  if (!record.exists) return {std::string("its record ") + output_record_name + " is missing"};
  if (record.damaged) return {std::string("its record ") + output_record_name + " is damaged"};
  for (const auto& name : required) {
    const auto it = record.entries.find(name);
    if (it == record.entries.end() || it->second.kind != Kind::whole) problems.push_back(name + " was never written whole");
  }
  for (const auto& [name, e] : record.entries) {
    if (e.kind != Kind::whole) continue;
    const fs::path file = folder / name;
    if (!fs::is_regular_file(file, ec)) {
      problems.push_back(name + " is missing");
      continue;
    }
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec || size != e.bytes) {
      problems.push_back(name + " differs from what was written (" + std::to_string(ec ? 0 : size) + " bytes, " +
                         std::to_string(e.bytes) + " written)");
      continue;
    }
    if (digest_of(file) != e.sha256) problems.push_back(name + " differs from what was written (sha256)");
  }
  return problems;
}

std::string folder_lock_holder(const fs::path& folder) {
  if (is_root(folder)) return "";
  const fs::path file = folder / output_lock_name;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return "";
  std::string holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      char buffer[32] = {};
      const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
      holder = n > 0 ? printable(trim(std::string(buffer, static_cast<std::size_t>(n)))) : std::string("unknown");
      if (holder.empty()) holder = "unknown";
    }
  } else {
    ::flock(fd, LOCK_UN);
  }
  ::close(fd);
  return holder;
}

}  // namespace usv
