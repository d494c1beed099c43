#pragma once
// Reading a file the user names (a config, a reproduce plan, a wave file, a summary given to
// `run --from`, a study's journal): the one reader every input goes through, so that each is read
// whole up to a cap, and only from a regular file or a pipe. A device such as /dev/zero never ends
// and a file far larger than any input of its kind is a mistake: both are refused with a ConfigError
// naming the file, what it is, and the cap, before memory runs out.
#include <cstddef>
#include <string>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct InputFileKind {
  std::string what;          // "config file": names the file in messages
  std::string allowed;       // what it should be: "an INI file"
  std::size_t max_bytes = 0;  // the most read; a larger file is refused
  std::string when_missing;  // said after "it is missing" (where else to look), may be empty
};

// The file's bytes. Throws ConfigError for an empty path, a missing or unreadable file, a directory,
// a file that is neither regular nor a pipe (a device, a socket: "it may never end"), and a file
// above kind.max_bytes; IoError when reading fails part-way (the system, not the input).
std::string read_input_file(const std::string& path, const InputFileKind& kind);

// The checks of read_input_file short of reading (empty path, missing, a directory, not a regular
// file or a pipe), for a reader that streams the file itself (a checksum).
void check_input_file(const std::string& path, const InputFileKind& kind);

// "4 MB", "1.3 GB": a cap as the messages state it.
std::string byte_size_text(std::size_t bytes);

}  // namespace usv
USVTRACK_API_END
