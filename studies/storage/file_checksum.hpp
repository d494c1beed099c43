#pragma once
// SHA-256 of a file (OpenSSL's EVP digest, streamed), so that a run summary names the exact input
// file a run read (waves.file): a changed file is seen before a run is redone from the summary.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

struct evp_md_ctx_st;

namespace usv {

// OpenSSL's streaming SHA-256 (EVP), freed on every path: bytes added in pieces, the digest in hex.
class Sha256 {
 public:
  Sha256();  // throws IoError when OpenSSL cannot start a digest
  void add(const char* bytes, std::size_t n);
  std::string hex();  // ends the digest

 private:
  std::unique_ptr<evp_md_ctx_st, void (*)(evp_md_ctx_st*)> context_;
};

struct FileChecksum {
  std::string sha256;  // 64 lower-case hex digits, as sha256sum prints them
  std::uintmax_t bytes = 0;
};

// Throws ConfigError naming the file when it cannot be opened, IoError when reading it fails.
FileChecksum file_checksum(const std::string& path);

// SHA-256 of a byte string, in hex.
std::string sha256_hex(const std::string& bytes);

}  // namespace usv
