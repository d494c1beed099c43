#pragma once
// A file written through path + ".tmp" and renamed into place by commit(), so that readers
// never see half a file. Destroyed without commit() (an exception, an interrupted study) it
// removes the temporary file and leaves what was at path untouched. Large tables are streamed
// through it row by row instead of being built in memory first.
#include <fstream>
#include <string>
#include <string_view>

namespace usv {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws ConfigError when path + ".tmp" cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Appends text; throws ConfigError as soon as the stream fails (disk full).
  void write(std::string_view text);
  // Flushes, checks that every byte was written and renames the file into place. Throws
  // ConfigError (disk full, the folder gone) and leaves no temporary file then.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace usv
