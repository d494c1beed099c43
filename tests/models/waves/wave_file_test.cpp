#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/waves/wave_file.hpp"
#include "usvtrack/models/waves/wave_kernel.hpp"

using namespace usv::waves;
using usv::Vec3;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("usvtrack_wave_file_test_" + name)).string();
}

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

const char* header = "i,j,omega,theta,amplitude,phase\n";

}  // namespace

TEST_CASE("export then import of a wave file gives bit-identical loads", "[waves]") {
  RealizationSettings s;
  s.seed = 77;
  const WaveRealization original = make_realization(s);
  const std::string path = temp_path("roundtrip.csv");
  write_wave_file(path, original, "seed 77\nsecond comment line");
  const WaveRealization back = read_wave_file(path);
  CHECK(back.omega == original.omega);
  CHECK(back.theta == original.theta);
  CHECK(back.amplitude == original.amplitude);
  CHECK(back.phase == original.phase);
  CHECK(back.band == original.band);
  CHECK(back.direction == original.direction);
  const VesselDimensions d;
  const WaveKernel a(original, d), b(back, d);
  for (double t : {0.0, 1.7, 33.3}) {
    const Vec3 eta(0.2, 1.0, 0.3 * t), nu(0.4, -0.1, 0.0);
    CHECK(a.evaluate(WavePhase::encounter, t, eta, nu).total() == b.evaluate(WavePhase::encounter, t, eta, nu).total());
    CHECK(reference_wave_loads(original, d, WavePhase::spatial, t, eta, nu).total() ==
          reference_wave_loads(back, d, WavePhase::spatial, t, eta, nu).total());
  }
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::remove(path.c_str());
}

TEST_CASE("a malformed wave file is rejected with its file, line and column named", "[waves]") {
  using Catch::Contains;
  const std::string ok_row = "0,0,8.5,1.5,0.001,2.0\n";
  SECTION("a wrong header") {
    const auto p = write_text("header.csv", "i,j,omega,theta,phase,amplitude\n" + ok_row);
    CHECK_THROWS_WITH(read_wave_file(p), Contains(p) && Contains("line 1") && Contains("header"));
  }
  SECTION("a row with too few columns") {
    const auto p = write_text("columns.csv", std::string(header) + ok_row + "0,1,8.5,1.6,0.001\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains(p) && Contains("line 3") && Contains("6 comma-separated"));
  }
  SECTION("a non-numeric cell") {
    const auto p = write_text("text.csv", std::string(header) + ok_row + "0,1,8.5,abc,0.001,2.0\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("line 3, column 4 (theta)") && Contains("'abc' is not a number"));
  }
  SECTION("a NaN") {
    const auto p = write_text("nan.csv", std::string("# comment\n") + header + "0,1,8.5,1.6,nan,2.0\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("line 3, column 5 (amplitude)") && Contains("finite"));
  }
  SECTION("a direction outside [0, 2 pi)") {
    const auto p = write_text("theta.csv", std::string(header) + "0,1,8.5,6.3,0.001,2.0\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("line 2, column 4") && Contains("[0, 2 pi)"));
  }
  SECTION("a negative frequency and a fractional index") {
    auto p = write_text("omega.csv", std::string(header) + "0,1,-8.5,1.0,0.001,2.0\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("column 3 (omega)"));
    p = write_text("index.csv", std::string(header) + "0.5,1,8.5,1.0,0.001,2.0\n");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("column 1 (i)"));
  }
  SECTION("a file truncated before, in or after the header") {
    auto p = write_text("empty.csv", "");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("no header"));
    p = write_text("only_header.csv", header);
    CHECK_THROWS_WITH(read_wave_file(p), Contains("no components"));
    p = write_text("cut.csv", std::string("# components: 3\n") + header + ok_row + "0,1,8.5,1.6,0.0");
    CHECK_THROWS_WITH(read_wave_file(p), Contains("line 4") && Contains("6 comma-separated"));
    p = write_text("short.csv", std::string("# components: 3\n") + header + ok_row + ok_row);
    CHECK_THROWS_WITH(read_wave_file(p), Contains("declares 3 components but holds 2"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_WITH(read_wave_file(temp_path("does_not_exist.csv")), Contains("cannot be opened"));
  }
}

TEST_CASE("the size bound of a wave file holds what is written, within a factor 1.5", "[waves]") {
  for (const int bands : {1, 7, 50}) {
    RealizationSettings s;
    s.seed = 5;
    s.frequency_bands = bands;
    s.directions = 13;
    const WaveRealization r = make_realization(s);
    const std::string comment = "seed 5\nspectrum ittc, " + std::to_string(bands) + " bands";
    const std::string path = temp_path("size.csv");
    write_wave_file(path, r, comment);
    const auto bytes = static_cast<double>(std::filesystem::file_size(path));
    const auto bound = static_cast<double>(wave_file_size_bound(r.size(), comment));
    INFO(bands << " bands: " << bytes << " bytes, bound " << bound);
    CHECK(bound >= bytes);
    if (r.size() > 100) CHECK(bound <= 1.5 * bytes);
    std::remove(path.c_str());
  }
  CHECK(wave_file_max_bytes > max_wave_components * 100);  // every row of the largest sea fits
}

TEST_CASE("a device is no wave file: it is refused before it is read", "[waves]") {
  CHECK_THROWS_WITH(read_wave_file("/dev/zero"), Catch::Contains("wave file '/dev/zero'") &&
                                                     Catch::Contains("character device"));
}
