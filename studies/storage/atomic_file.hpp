#pragma once
// A file written through path + ".tmp" and renamed into place by commit(), so that readers
// never see half a file. Destroyed without commit() (an exception, an interrupted study) it
// removes the temporary file and leaves what was at path untouched. Large tables are streamed
// through it row by row instead of being built in memory first. A process ended at once by a
// signal removes the temporary files open at that moment (remove_open_temporary_files).
// Inside an output folder, the file is recorded in the folder's record as it is begun and, on
// commit(), with its size and the SHA-256 of the bytes that went through it
// (studies/storage/output_record.hpp).
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace usv {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws IoError when path + ".tmp" cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Appends text; throws IoError as soon as the stream fails (disk full).
  void write(std::string_view text);
  // Flushes, checks that every byte was written and renames the file into place. Throws
  // IoError (disk full, the folder gone) and leaves no temporary file then.
  void commit();

 private:
  class Buffer;  // a std::streambuf over the temporary file's descriptor that digests what it writes
  std::string path_, tmp_;
  std::unique_ptr<Buffer> buffer_;
  std::ostream out_;
  bool committed_ = false;
  int slot_ = -1;  // where the temporary path is listed for remove_open_temporary_files, or -1
};

// Removes every AtomicFile's temporary file that is open now. Async-signal-safe (unlink(2) over
// a fixed table), for a signal handler that ends the process at once; the files themselves are
// left to the kernel to close.
void remove_open_temporary_files() noexcept;

// True once remove_open_temporary_files has begun: the process is ending at once (a second signal),
// so no file is committed and no journal record written from then on (a run in flight is discarded,
// not recorded). Async-signal-safe.
bool files_closed_for_ending() noexcept;

}  // namespace usv
