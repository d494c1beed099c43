#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/storage/file_checksum.hpp"

using namespace usv;

TEST_CASE("SHA-256 reproduces the FIPS 180-4 example digests") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Two blocks: the 448-bit message of FIPS 180-4's examples.
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // 1,000,000 times 'a', the long example.
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("a file's checksum is its content's SHA-256 and its size, and a missing file is a clear error") {
  const auto path = usv::testing::scratch_path("checksum.txt");
  { std::ofstream(path, std::ios::binary) << "abc"; }
  const FileChecksum sum = file_checksum(path.string());
  CHECK(sum.sha256 == sha256_hex("abc"));
  CHECK(sum.bytes == 3);
  try {
    file_checksum((path.parent_path() / "missing.txt").string());
    FAIL("no error for a missing file");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("missing.txt") != std::string::npos);
  }
}
