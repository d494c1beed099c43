#pragma once
// SHA-256 of a file (OpenSSL's EVP digest, streamed), so that a run summary names the exact input
// file a run read (waves.file): a changed file is seen before a run is redone from the summary.
#include <cstdint>
#include <string>

namespace usv {

struct FileChecksum {
  std::string sha256;  // 64 lower-case hex digits, as sha256sum prints them
  std::uintmax_t bytes = 0;
};

// Throws ConfigError naming the file when it cannot be opened, IoError when reading it fails.
FileChecksum file_checksum(const std::string& path);

// SHA-256 of a byte string, in hex.
std::string sha256_hex(const std::string& bytes);

}  // namespace usv
