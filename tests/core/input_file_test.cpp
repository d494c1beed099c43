// The reader of every input file: whole files up to a cap, from regular files and pipes only.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"

using namespace usv;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() / ("usvtrack-input-file-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

const InputFileKind small{"test file", "a test file", 100, "look elsewhere"};

}  // namespace

TEST_CASE("an input file is read whole up to its cap, and a larger one is refused naming the cap") {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "fits") << std::string(100, 'a');
  CHECK(read_input_file((dir / "fits").string(), small) == std::string(100, 'a'));
  std::ofstream(dir / "over") << std::string(101, 'a');
  CHECK_THROWS_WITH(read_input_file((dir / "over").string(), small),
                    Catch::Contains("test file '" + (dir / "over").string() + "'") &&
                        Catch::Contains("larger than 100 bytes") && Catch::Contains("allowed: a test file"));
  CHECK(byte_size_text(4'000'000) == "4 MB");
  CHECK(byte_size_text(1'231'000'000) == "1.23 GB");
  fs::remove_all(dir);
}

TEST_CASE("a device, a directory, a missing file and an empty path are refused before anything is read") {
  CHECK_THROWS_WITH(read_input_file("/dev/zero", small),
                    Catch::Contains("'/dev/zero' is a character device") && Catch::Contains("may never end"));
  CHECK_THROWS_WITH(read_input_file("/dev/urandom", small), Catch::Contains("character device"));
  CHECK_THROWS_WITH(check_input_file("/dev/zero", small), Catch::Contains("character device"));
  const fs::path dir = scratch_dir();
  CHECK_THROWS_WITH(read_input_file(dir.string(), small), Catch::Contains("is a directory"));
  CHECK_THROWS_WITH(read_input_file((dir / "none").string(), small),
                    Catch::Contains("cannot be opened: it is missing; look elsewhere"));
  CHECK_THROWS_WITH(read_input_file("", small), Catch::Contains("the path is empty"));
  CHECK_THROWS_AS(read_input_file("/dev/zero", small), ConfigError);
  fs::remove_all(dir);
}

TEST_CASE("a pipe is read to its end, and held to the cap as it comes") {
  const fs::path dir = scratch_dir();
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::thread writer([&] { std::ofstream(fifo) << "a = 1\n"; });
  CHECK(read_input_file(fifo.string(), small) == "a = 1\n");
  writer.join();
  std::thread flood([&] { std::ofstream(fifo) << std::string(1000, 'x'); });
  CHECK_THROWS_WITH(read_input_file(fifo.string(), small), Catch::Contains("larger than 100 bytes"));
  flood.join();
  fs::remove_all(dir);
}
