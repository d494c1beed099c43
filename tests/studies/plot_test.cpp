#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

int run_plot(const fs::path& folder) {
  const std::string cmd = std::string("/usr/bin/python3 ") + USVTRACK_SOURCE_DIR + "/scripts/plot.py '" +
                          folder.string() + "' > '" + folder.string() + "/plot-test.log' 2>&1";
  return std::system(cmd.c_str());
}

void require_figures(const fs::path& folder, std::initializer_list<const char*> names) {
  for (const char* name : names)
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = folder / "figures" / (std::string(name) + ext);
      INFO(f.string());
      REQUIRE(fs::exists(f));
      CHECK(fs::file_size(f) > 1000);
    }
}

}  // namespace

TEST_CASE("plot.py draws every figure of a comparison, including the adaptive estimate, as PNG and SVG") {
  const auto out = scratch_path("plot-compare");
  REQUIRE(run_cli("compare --config " + std::string(USVTRACK_SOURCE_DIR) +
                  "/configs/paper-5.2.ini --controllers adaptive-pt-ntsmc,ftsmc --set simulation.duration=4"
                  " --quiet --out " + out.string())
              .status == 0);
  REQUIRE(run_plot(out) == 0);
  require_figures(out, {"trajectory", "errors", "sliding", "inputs", "wave_loads", "velocity", "adaptive"});
}

TEST_CASE("plot.py draws the figures of a sweep and of a single run folder") {
  const auto sweep = scratch_path("plot-sweep");
  REQUIRE(run_cli("sweep --config " + std::string(USVTRACK_SOURCE_DIR) +
                  "/configs/paper-5.1.ini --grid pt-ntsmc.predefined_time=1,2 --set simulation.duration=3 --quiet"
                  " --out " + sweep.string())
              .status == 0);
  REQUIRE(run_plot(sweep) == 0);
  require_figures(sweep, {"trajectory", "errors", "sliding", "inputs", "wave_loads", "velocity"});
  // No controller state with an estimate: no adaptive figure.
  CHECK_FALSE(fs::exists(sweep / "figures" / "adaptive.png"));

  const fs::path run = sweep / "runs" / "1";
  REQUIRE(run_plot(run) == 0);
  require_figures(run, {"trajectory", "errors", "inputs"});
}

TEST_CASE("reproduce draws the figures its plan names and links them from REPORT.md") {
  const auto work = scratch_path("plot-reproduce");
  fs::create_directories(work);
  fs::copy_file(fs::path(USVTRACK_SOURCE_DIR) / "configs/paper-5.1.ini", work / "paper-5.1.ini");
  std::ofstream(work / "plan.ini") << "[reproduce]\nstudies = one\n\n[one]\nkind = compare\nconfig = paper-5.1.ini\n"
                                      "controllers = pt-ntsmc\nset.simulation.duration = 2\n"
                                      "figures = 4:trajectory, 7:inputs\n";
  const auto out = work / "out";
  const auto r = run_cli("reproduce --plan " + (work / "plan.ini").string() + " --quiet --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  require_figures(out / "one", {"trajectory", "inputs"});
  CHECK_THAT(read_text(out / "REPORT.md"), Catch::Contains("Fig. 4 (trajectories in the plane): [one/figures/trajectory.png]"));
}
