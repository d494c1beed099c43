#include "usvtrack/studies/storage/file_checksum.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>

#include <array>
#include <limits>
#include <fstream>
#include <memory>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

// OpenSSL initialised when the library loads, without the exit handler it would otherwise register
// at its first use: that handler would run before the ones registered earlier (exit handlers run
// last-registered first), and a thread still writing a file (digesting it) while the process ends
// would find OpenSSL gone. What it holds goes with the process.
const bool openssl_ready = OPENSSL_init_crypto(OPENSSL_INIT_NO_ATEXIT, nullptr) == 1;

}  // namespace

Sha256::Sha256() : context_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
  if (!openssl_ready || !context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1)
    throw IoError("OpenSSL cannot start a SHA-256 digest");
}

void Sha256::add(const char* bytes, std::size_t n) {
  if (n > 0 && EVP_DigestUpdate(context_.get(), bytes, n) != 1) throw IoError("OpenSSL SHA-256: update failed");
}

std::string Sha256::hex() {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context_.get(), digest.data(), &length) != 1) throw IoError("OpenSSL SHA-256: final failed");
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (unsigned int i = 0; i < length; ++i) {
    text.push_back(digits[digest[i] >> 4]);
    text.push_back(digits[digest[i] & 0xf]);
  }
  return text;
}

std::string sha256_hex(const std::string& bytes) {
  Sha256 digest;
  digest.add(bytes.data(), bytes.size());
  return digest.hex();
}

FileChecksum file_checksum(const std::string& path) {
  // A device in place of an input file would be digested for ever.
  check_input_file(path, {"input file", "a regular file", std::numeric_limits<std::size_t>::max(), ""});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read '" + printable(path, 400) + "' to checksum it");
  Sha256 digest;
  FileChecksum checksum;
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), buffer.size());
    const auto n = static_cast<std::size_t>(in.gcount());
    digest.add(buffer.data(), n);
    checksum.bytes += n;
  }
  if (in.bad()) throw IoError("reading '" + printable(path, 400) + "' failed");
  checksum.sha256 = digest.hex();
  return checksum;
}

}  // namespace usv
