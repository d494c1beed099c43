#include "usvtrack/studies/storage/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <optional>
#include <sstream>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/text.hpp"
#include "usvtrack/studies/records/result_fields.hpp"
#include "usvtrack/studies/storage/atomic_file.hpp"
#include "usvtrack/studies/storage/record_text.hpp"
#include "usvtrack/studies/storage/write_scope.hpp"
#include "usvtrack/studies/storage/output_record.hpp"

namespace usv {

namespace {

using record_text::escape;
using record_text::fnv1a;
using record_text::hex16;

constexpr const char* magic = "usvtrack-journal";
constexpr const char* version = "2";  // 2: the fields of studies/records/result_fields.hpp

std::optional<std::string> unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      out += text[i];
      continue;
    }
    if (++i == text.size()) return std::nullopt;
    switch (text[i]) {
      case '\\': out += '\\'; break;
      case 't': out += '\t'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      default: return std::nullopt;
    }
  }
  return out;
}

// Fields of one record, in order.
class RecordWriter {
 public:
  RecordWriter& text(const std::string& s) {
    if (fields_++ > 0) line_ += '\t';
    line_ += escape(s);
    return *this;
  }
  RecordWriter& integer(long v) { return text(std::to_string(v)); }
  std::string finish() const { return line_ + "\t" + hex16(fnv1a(line_)) + "\n"; }

 private:
  std::string line_;
  std::size_t fields_ = 0;
};

struct BadRecord {
  std::string what;
};

class RecordReader {
 public:
  explicit RecordReader(std::vector<std::string> fields) : fields_(std::move(fields)) {}
  const std::string& text() {
    if (next_ >= fields_.size()) throw BadRecord{"too few fields"};
    return fields_[next_++];
  }
  long integer() {
    const std::string& s = text();
    long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) throw BadRecord{"'" + s + "' is no integer"};
    return v;
  }
  void expect_end() const {
    if (next_ != fields_.size()) throw BadRecord{"too many fields"};
  }

 private:
  std::vector<std::string> fields_;
  std::size_t next_ = 0;
};

// The fields of a line whose hash checks out; nullopt for a damaged line.
std::optional<std::vector<std::string>> intact_fields(const std::string& line) {
  const auto tab = line.rfind('\t');
  if (tab == std::string::npos) return std::nullopt;
  const std::string body = line.substr(0, tab);
  if (line.substr(tab + 1) != hex16(fnv1a(body))) return std::nullopt;
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto end = body.find('\t', start);
    const auto field = unescape(body.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (!field) return std::nullopt;
    fields.push_back(*field);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return fields;
}

JournalHeader header_from(RecordReader& r) {
  if (r.text() != magic) throw BadRecord{"not a usvtrack journal"};
  const std::string v = r.text();
  if (v != version) throw BadRecord{"journal format " + v + " (this usvtrack reads format " + version + ")"};
  JournalHeader h;
  h.kind = r.text();
  const long runs = r.integer();
  if (runs < 0) throw BadRecord{"a negative run count"};
  h.runs = static_cast<std::size_t>(runs);
  h.fingerprint = r.text();
  r.expect_end();
  return h;
}

std::size_t run_from(RecordReader& r, std::string& label, StudyRunResult& out) {
  if (r.text() != "run") throw BadRecord{"not a run record"};
  const long index = r.integer();
  if (index < 0) throw BadRecord{"a negative run index"};
  label = r.text();
  visit_study_run_result(out, [&](const FieldInfo& field, auto& value) {
    for_each_column(field, value, [&](const Column& column, auto& scalar) {
      const std::string& text = r.text();
      if (!read_scalar_text(text, scalar)) throw BadRecord{"'" + text + "' is no value of " + column.name()};
    });
  });
  r.expect_end();
  return static_cast<std::size_t>(index);
}

[[noreturn]] void io_error(const std::string& what, const std::string& path) {
  throw IoError(what + " '" + printable(path, 400) + "': " + std::strerror(errno));
}

void sync_directory_of(const std::string& path) {
  // The file's entry in its folder must reach the disk too, or a power cut can lose the file.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string journal_path(const std::string& out_dir) { return (std::filesystem::path(out_dir) / "journal").string(); }

std::string journal_header_line(const JournalHeader& header) {
  return RecordWriter()
      .text(magic)
      .text(version)
      .text(header.kind)
      .integer(static_cast<long>(header.runs))
      .text(header.fingerprint)
      .finish();
}

std::string journal_run_line(std::size_t index, const std::string& label, const StudyRunResult& r) {
  RecordWriter w;
  w.text("run").integer(static_cast<long>(index)).text(label);
  visit_study_run_result(r, [&](const FieldInfo& field, const auto& value) {
    for_each_column(field, value, [&](const Column&, const auto& scalar) { w.text(scalar_text(scalar)); });
  });
  return w.finish();
}

JournalContents parse_journal(const std::string& text, const std::string& name) {
  JournalContents out;
  std::size_t start = 0, line_number = 0;
  while (start < text.size()) {
    ++line_number;
    const auto newline = text.find('\n', start);
    const bool complete = newline != std::string::npos;
    const std::string line = text.substr(start, complete ? newline - start : std::string::npos);
    const std::size_t next = complete ? newline + 1 : text.size();
    const bool last = next >= text.size();
    const auto fields = complete ? intact_fields(line) : std::nullopt;
    const auto damaged = [&](const std::string& why) -> JournalContents {
      if (last) {
        out.torn_tail = true;  // the process died while writing it
        return out;
      }
      throw ConfigError(name + " line " + std::to_string(line_number) + ": " + why +
                        "; the journal is damaged (start the study afresh with --force)");
    };
    if (!fields) return damaged("torn or altered record");
    try {
      RecordReader reader(*fields);
      if (!out.has_header) {
        out.header = header_from(reader);
        out.has_header = true;
      } else {
        StudyRunResult result;
        std::string label;
        const std::size_t index = run_from(reader, label, result);
        if (index >= out.header.runs)
          throw BadRecord{"run " + std::to_string(index) + " of a study of " + std::to_string(out.header.runs) +
                          " runs"};
        if (!out.finished.emplace(index, std::move(result)).second)
          throw BadRecord{"run " + std::to_string(index) + " is recorded twice"};
        out.labels[index] = label;
      }
    } catch (const BadRecord& e) {
      // An intact line that does not parse was not torn: it is never dropped.
      throw ConfigError(name + " line " + std::to_string(line_number) + ": " + e.what);
    }
    out.valid_bytes = next;
    start = next;
  }
  return out;
}

JournalContents read_journal(const std::string& path) {
  // No cap of its own: a journal holds a line per run of its study, whose size output.max_bytes
  // bounded when the study started; a device or a socket in its place is refused.
  const InputFileKind kind{"journal", "the journal a study wrote", std::numeric_limits<std::size_t>::max(), ""};
  return parse_journal(read_input_file(path, kind), path);
}

JournalWriter JournalWriter::create(const std::string& path, const JournalHeader& header) {
  record_appended_file(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) io_error("cannot create the journal", path);
  JournalWriter writer(fd, path);
  writer.append_line(journal_header_line(header));
  sync_directory_of(path);
  return writer;
}

JournalWriter JournalWriter::rewrite(const std::string& path, const JournalHeader& header,
                                     const std::map<std::size_t, StudyRunResult>& finished,
                                     const std::map<std::size_t, std::string>& labels) {
  const std::string tmp = path + ".tmp";
  {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) io_error("cannot write", tmp);
    JournalWriter writer(fd, tmp);
    writer.append_line(journal_header_line(header));
    for (const auto& [index, result] : finished) writer.append_run(index, labels.at(index), result);
    writer.sync();
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) io_error("cannot replace the journal", path);
  sync_directory_of(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) io_error("cannot open the journal", path);
  return JournalWriter(fd, path);
}

JournalWriter JournalWriter::resume(const std::string& path, std::size_t valid_bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) io_error("cannot open the journal", path);
  JournalWriter writer(fd, path);
  // A torn last record would otherwise run into the next one.
  if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0) io_error("cannot cut the torn end of the journal", path);
  return writer;
}

JournalWriter::JournalWriter(JournalWriter&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)), last_sync_(other.last_sync_) {
  other.fd_ = -1;
}

JournalWriter::~JournalWriter() {
  if (fd_ < 0) return;
  ::fsync(fd_);  // a destructor cannot report; the records were written already
  ::close(fd_);
}

void JournalWriter::sync() {
  if (::fsync(fd_) != 0) io_error("cannot sync the journal", path_);
  last_sync_ = std::chrono::steady_clock::now();
}

void JournalWriter::append_run(std::size_t index, const std::string& label, const StudyRunResult& result) {
  append_line(journal_run_line(index, label, result));
}

void JournalWriter::append_line(const std::string& line) {
  if (output_writes_closed()) return;  // a second signal: this run is discarded, not recorded
  const OutputWriteScope writing(path_);
  // One write per record: a kill leaves at most the last record torn, never two interleaved.
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      io_error("cannot write the journal", path_);
    }
    written += static_cast<std::size_t>(n);
  }
  if (std::chrono::steady_clock::now() - last_sync_ >= std::chrono::seconds(1)) sync();
}

}  // namespace usv
