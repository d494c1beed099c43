#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/studies/drivers/work_precision.hpp"
#include "tests/studies/cli_test_support.hpp"

using namespace usv;
using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

const std::string config_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

struct CsvRow {
  std::map<std::string, std::string> field;
  double real(const std::string& key) const { return std::stod(field.at(key)); }
};

// Splits on commas; the rows this test reads have no quoted field (every setting completes).
std::vector<CsvRow> read_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string name;
    while (std::getline(h, name, ',')) header.push_back(name);
  }
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream l(line);
    CsvRow row;
    std::string value;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (!std::getline(l, value, ',')) value.clear();
      row.field[header[i]] = value;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("the work-precision CSV holds the asked settings, and the error falls as BDF's and erk's tolerance and RK4's step shrink") {
  const fs::path out = scratch_path("work-precision");
  // 2 s of section 5.1 cover the predefined time T = 1 s, where the error is made.
  const auto r = run_cli("work-precision --config " + config_51 +
                         " --set simulation.duration=2 --tolerances 1e-4,1e-6,1e-8 --steps 4e-3,1e-3,1e-4"
                         " --erk-pairs bogacki_shampine_3,dormand_prince_5 --no-figures --jobs 2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto rows = read_csv(read_text(out / "work_precision.csv"));
  // The reference, then 3 tolerances for each CVODE method and each erk pair, and 3 RK4 steps.
  REQUIRE(rows.size() == 16);
  CHECK(rows[0].field.at("method") == "reference");
  CHECK(rows[0].real("rtol") == 1e-12);
  CHECK(rows[0].real("atol") == 1e-14);
  const std::vector<std::string> methods{"bdf", "bdf", "bdf", "adams", "adams", "adams", "erk", "erk",
                                         "erk", "erk", "erk", "erk", "rk4", "rk4", "rk4"};
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const auto& row = rows[i + 1];
    INFO("row " << i + 1);
    CHECK(row.field.at("method") == methods[i]);
    CHECK(row.field.at("erk_pair") == (methods[i] != "erk" ? "" : i < 9 ? "bogacki_shampine_3" : "dormand_prince_5"));
    CHECK(row.field.at("status") == "completed");
    CHECK(row.real("steps") > 0);
    CHECK(row.real("rhs_evals") >= row.real("steps"));
    if (methods[i] == "rk4") {
      CHECK(row.real("step") == std::vector<double>{4e-3, 1e-3, 1e-4}[i - 12]);
      // Four evaluations a step, plus the first and one at T.
      CHECK(row.real("rhs_evals") == 4 * row.real("steps") + 2);
    } else {
      const double rtol = std::vector<double>{1e-4, 1e-6, 1e-8}[i % 3];
      CHECK(row.real("rtol") == Approx(rtol));
      CHECK(row.real("atol") == Approx(rtol * 1e-2));  // the default --atol-ratio
    }
  }
  for (std::size_t i : {1u, 2u, 7u, 8u, 10u, 11u, 13u, 14u}) {  // the next row is tighter (bdf; erk; rk4)
    INFO("rows " << i << " and " << i + 1);
    CHECK(rows[i + 1].real("max_eta_error") < rows[i].real("max_eta_error"));
    CHECK(rows[i + 1].real("rhs_evals") > rows[i].real("rhs_evals"));
  }
  // The first 0.5 s are stiff for an explicit method: RK4 gains far less than its order promises
  // until the step resolves them (docs/PERFORMANCE.md); ten times the work buys a factor 13 here.
  CHECK(rows[15].real("max_eta_error") < rows[14].real("max_eta_error") / 5.0);
  // The tightest BDF setting is close to the reference, whose own rtol is four decades below.
  CHECK(rows[3].real("max_eta_error") < 1e-5);
  CHECK(rows[3].real("iae_relative_error") < 1e-5);
  // So are erk's, each pair at rtol 1e-8.
  CHECK(rows[9].real("max_eta_error") < 1e-5);
  CHECK(rows[12].real("max_eta_error") < 1e-5);
}

TEST_CASE("work-precision refuses a non-positive RK4 step with exit status 2 and writes nothing") {
  const fs::path out = scratch_path("work-precision-bad");
  const auto r = run_cli("work-precision --config " + config_51 + " --steps 1e-3,0 --out " + out.string());
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find("RK4 step") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const auto t = run_cli("work-precision --config " + config_51 + " --tolerances 1e-4,abc --out " + out.string());
  CHECK(t.status == 2);
  CHECK(t.output.find("abc") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("work-precision refuses an unknown method or erk pair with exit status 2, naming what is allowed") {
  const fs::path out = scratch_path("work-precision-bad-method");
  const auto m = run_cli("work-precision --config " + config_51 + " --methods bdf,rk45 --out " + out.string());
  CHECK(m.status == 2);
  CHECK_THAT(m.output, Catch::Contains("rk45") && Catch::Contains("bdf, adams, erk"));
  const auto p = run_cli("work-precision --config " + config_51 + " --erk-pairs heun --out " + out.string());
  CHECK(p.status == 2);
  CHECK_THAT(p.output, Catch::Contains("heun") && Catch::Contains("dormand_prince_5"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("run_work_precision refuses a tolerance outside (0, 1) before running anything") {
  WorkPrecisionRequest request;
  request.config = config_51;
  request.out_dir = scratch_path("work-precision-direct").string();
  request.tolerances = {1e-6, 2.0};
  request.figures = false;
  CHECK_THROWS_AS(run_work_precision(request), ConfigError);
  CHECK_FALSE(fs::exists(fs::path(request.out_dir) / "work_precision.csv"));
}
