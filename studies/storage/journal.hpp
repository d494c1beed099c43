#pragma once
// DIR/journal: the runs of a study that have finished, one line each, appended and synced to
// disk as each run finishes, so that a study stopped by a signal, a kill or a crash goes on
// with --resume where it stopped and writes the outputs an uninterrupted study writes.
//
// Text, one record per line; fields are separated by tabs (a tab, newline, carriage return
// or backslash inside a field is written \t, \n, \r, \\). The last field of every line is
// the FNV-1a 64-bit hash (16 hex digits) of the line before that field's tab. A line that
// lacks its newline or its hash is torn (the process died while writing it); the last line
// may be torn and is then dropped, any other damaged line is an error.
//   usvtrack-journal  1  KIND  RUNS  FINGERPRINT  HASH
//   run  INDEX  LABEL  <every field of studies/records/result_fields.hpp, in its order>  HASH
// Numbers are written in their shortest exact form (format_real), so they read back to the
// same doubles; an undefined optional value is an empty field, a bool 1 or 0.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/records/study_run.hpp"

namespace usv {

// out_dir/journal
std::string journal_path(const std::string& out_dir);

// --resume found the journal of another study in the folder (exit status 2, nothing run).
class JournalMismatch : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct JournalHeader {
  std::string kind;         // "sweep", "montecarlo", "compare"
  std::size_t runs = 0;     // runs of the study
  std::string fingerprint;  // study_fingerprint of its definition
};

struct JournalContents {
  bool has_header = false;  // false: empty, or only a torn header (no run finished)
  JournalHeader header;
  std::map<std::size_t, StudyRunResult> finished;  // by run index
  std::map<std::size_t, std::string> labels;       // the label each record was written with
  std::size_t valid_bytes = 0;  // length of the intact lines; what follows is a torn tail
  bool torn_tail = false;
};

std::string journal_header_line(const JournalHeader& header);
std::string journal_run_line(std::size_t index, const std::string& label, const StudyRunResult& result);

// Parses a journal's text; `name` names it in messages. Throws ConfigError for a damaged line
// that is not the last one.
JournalContents parse_journal(const std::string& text, const std::string& name);
// Reads path; throws ConfigError when it cannot be read or is damaged.
JournalContents read_journal(const std::string& path);

// Appends records to a journal, each written with one write(2) before append_run returns: a
// killed process (SIGKILL included) loses no record, since the kernel holds what was written.
// Against a crash of the machine itself the journal is synced (fsync) at most once a second and
// when the writer closes: an fsync per record cost 5-24 ms here, more than a short run.
class JournalWriter {
 public:
  // Starts a journal at path (replacing any file there) with its header.
  static JournalWriter create(const std::string& path, const JournalHeader& header);
  // Writes the journal at path afresh with these records only (whole, then renamed into place) and
  // continues it: --resume drops the records of runs whose folders no longer hold what they wrote.
  static JournalWriter rewrite(const std::string& path, const JournalHeader& header,
                               const std::map<std::size_t, StudyRunResult>& finished,
                               const std::map<std::size_t, std::string>& labels);
  // Continues the journal at path after its first valid_bytes bytes (a torn tail is cut off).
  static JournalWriter resume(const std::string& path, std::size_t valid_bytes);

  JournalWriter(JournalWriter&& other) noexcept;
  JournalWriter& operator=(JournalWriter&&) = delete;
  JournalWriter(const JournalWriter&) = delete;
  ~JournalWriter();

  void append_run(std::size_t index, const std::string& label, const StudyRunResult& result);

 private:
  JournalWriter(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  void append_line(const std::string& line);
  void sync();
  int fd_ = -1;
  std::string path_;
  std::chrono::steady_clock::time_point last_sync_ = std::chrono::steady_clock::now();
};

}  // namespace usv
