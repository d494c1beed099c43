#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/models/waves/wave_disturbance.hpp"
#include "usvtrack/models/waves/wave_file.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv::waves;
using usv::Vec3;

namespace {

const std::string paper_52 = USVTRACK_SOURCE_DIR "/configs/paper-5.2.ini";

std::unique_ptr<usv::Disturbance> make_waves(const std::vector<std::string>& overrides) {
  const usv::ParameterValues v = usv::load_scenario_values(paper_52, overrides);
  return usv::DisturbanceRegistry::instance().find("waves")->create(usv::ParameterView(v, "waves."));
}

int run_cli(const std::string& args) {
  const int status = std::system((std::string(USVTRACK_CLI) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("usvtrack_waves_test_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

}  // namespace

TEST_CASE("the waves disturbance of paper-5.2 reads the paper's sea and gives bit-identical loads for the same seed", "[waves]") {
  const auto a = make_waves({}), b = make_waves({});
  const auto& wa = dynamic_cast<const WaveDisturbance&>(*a);
  CHECK(wa.realization().size() == 2500);
  CHECK(wa.signal_names().size() == 6);
  for (double t : {0.0, 0.5, 7.25, 40.0}) {
    const Vec3 eta(0.3 * t, -1.0, 0.1 * t), nu(0.4, 0.05, 0.02);
    CHECK(a->force(t, eta, nu) == b->force(t, eta, nu));
    double s[6];
    a->signals(t, eta, nu, s);
    const Vec3 sum(s[0] + s[3], s[1] + s[4], s[2] + s[5]);
    CHECK((sum - a->force(t, eta, nu)).norm() <= 1e-12 * (1.0 + sum.norm()));
  }
  const auto c = make_waves({"waves.seed=2"});
  CHECK(c->force(1.0, Vec3(0, 0, 0.2), Vec3(0.4, 0, 0)) != a->force(1.0, Vec3(0, 0, 0.2), Vec3(0.4, 0, 0)));
}

TEST_CASE("first-order-only and drift-only seas keep just their part of the load", "[waves]") {
  const auto both = make_waves({}), first = make_waves({"waves.loads=first-order"}), drift = make_waves({"waves.loads=drift"});
  const Vec3 eta(1.0, 2.0, 0.6), nu(0.5, 0.1, 0.0);
  const Vec3 f = first->force(3.0, eta, nu), d = drift->force(3.0, eta, nu);
  CHECK(f != Vec3::Zero());
  CHECK(d != Vec3::Zero());
  CHECK((f + d - both->force(3.0, eta, nu)).norm() <= 1e-12 * both->force(3.0, eta, nu).norm());
}

TEST_CASE("bad [waves] values are rejected before anything runs, naming the key or the file", "[waves]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(make_waves({"waves.significant_height=0"}), Contains("waves.significant_height"));
  CHECK_THROWS_WITH(make_waves({"waves.peak_period=-1"}), Contains("waves.peak_period"));
  CHECK_THROWS_WITH(make_waves({"waves.length=0"}), Contains("waves.length"));
  CHECK_THROWS_WITH(make_waves({"waves.frequency_bands=0"}), Contains("waves.frequency_bands"));
  CHECK_THROWS_WITH(make_waves({"waves.direction_max=360"}), Contains("waves.direction_max"));
  CHECK_THROWS_WITH(make_waves({"waves.direction_min=155", "waves.direction_max=25"}), Contains("empty"));
  CHECK_THROWS_WITH(make_waves({"waves.file=/nonexistent/sea.csv"}), Contains("/nonexistent/sea.csv"));
}

TEST_CASE("usvtrack waves exports a realization that a scenario loads back to the same run", "[waves]") {
  const std::string dir = temp_dir("export");
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/sea.csv";
  REQUIRE(run_cli("waves --config " + paper_52 + " --seed 5 --export " + csv) == 0);
  const WaveRealization r = read_wave_file(csv);
  CHECK(r.size() == 2500);
  const auto seeded = make_waves({"waves.seed=5"}), loaded = make_waves({"waves.file=" + csv});
  for (double t : {0.1, 2.0, 30.0}) {
    const Vec3 eta(0.1, 0.2, 0.3 + t), nu(0.3, 0.0, 0.1);
    CHECK(seeded->force(t, eta, nu) == loaded->force(t, eta, nu));
  }
  // A broken file stops the run with exit status 2 and writes nothing.
  std::ofstream(dir + "/bad.csv") << "i,j,omega,theta,amplitude,phase\n0,0,1.0,x,0.1,0.2\n";
  CHECK(run_cli("run --config " + paper_52 + " --set waves.file=" + dir + "/bad.csv --out " + dir + "/bad_run") == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/bad_run/timeseries.csv"));
  CHECK(run_cli("waves --config " + paper_52 + " --set waves.significant_height=-1 --export " + dir + "/x.csv") == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/x.csv"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("usvtrack run of paper-5.2 with pt-ntsmc runs through waves and saturation and records the wave loads", "[waves]") {
  const std::string dir = temp_dir("run52");
  REQUIRE(run_cli("run --config " + paper_52 + " --controller pt-ntsmc --set simulation.duration=4 --out " + dir) == 0);
  const std::string series = read_all(dir + "/timeseries.csv");
  const std::string head = series.substr(0, series.find('\n'));
  for (const char* name : {"dist_first_order_X", "dist_first_order_Y", "dist_first_order_N", "dist_drift_X",
                           "dist_drift_Y", "dist_drift_N"})
    CHECK(head.find(name) != std::string::npos);
  CHECK(std::count(series.begin(), series.end(), '\n') > 300);
  std::filesystem::remove_all(dir);
}

TEST_CASE("waves.kernel_precision = single reaches the kernel and moves the loads by at most its bound, double by nothing", "[waves]") {
  const auto plain = make_waves({}), dbl = make_waves({"waves.kernel_precision=double"}),
             single = make_waves({"waves.kernel_precision=single"});
  const auto& kd = dynamic_cast<const WaveDisturbance&>(*dbl).kernel();
  const auto& ks = dynamic_cast<const WaveDisturbance&>(*single).kernel();
  CHECK(kd.precision() == KernelPrecision::double_precision);
  CHECK(dynamic_cast<const WaveDisturbance&>(*plain).kernel().precision() == KernelPrecision::double_precision);
  CHECK(ks.precision() == KernelPrecision::single_precision);
  int moved = 0;
  for (double t : {0.0, 0.5, 7.25, 40.0}) {
    const Vec3 eta(0.3 * t, -1.0, 0.1 * t), nu(0.4, 0.05, 0.02);
    CHECK(plain->force(t, eta, nu) == dbl->force(t, eta, nu));
    const Vec3 a = single->force(t, eta, nu), b = dbl->force(t, eta, nu);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(a[i] - b[i]) <= ks.rounding_bound()[i] + 1e-12 * kd.largest_load()[i]);
    moved += a != b ? 1 : 0;
  }
  CHECK(moved > 0);  // the key is not ignored
  using Catch::Contains;
  CHECK_THROWS_WITH(make_waves({"waves.kernel_precision=half"}), Contains("waves.kernel_precision") && Contains("single"));
}

TEST_CASE("usvtrack run records waves.kernel_precision, and double gives the same metrics as no setting", "[waves]") {
  const std::string dir = temp_dir("precision");
  const std::string base = "run --config " + paper_52 + " --set simulation.duration=1 --set output.timeseries=false";
  REQUIRE(run_cli(base + " --out " + dir + "/plain") == 0);
  REQUIRE(run_cli(base + " --set waves.kernel_precision=double --out " + dir + "/double") == 0);
  REQUIRE(run_cli(base + " --set waves.kernel_precision=single --out " + dir + "/single") == 0);
  // From the metrics to the solver's counts; the timing after them differs from run to run.
  auto metrics = [](const std::string& summary) {
    const std::size_t from = summary.find("\"metrics\""), to = summary.find("\"timing\"");
    REQUIRE(from < to);
    REQUIRE(to != std::string::npos);
    return summary.substr(from, to - from);
  };
  const std::string plain = read_all(dir + "/plain/summary.json"), dbl = read_all(dir + "/double/summary.json"),
                    single = read_all(dir + "/single/summary.json");
  CHECK(metrics(plain) == metrics(dbl));
  CHECK(dbl.find("\"waves.kernel_precision\": \"double\"") != std::string::npos);
  CHECK(single.find("\"waves.kernel_precision\": \"single\"") != std::string::npos);
  std::filesystem::remove_all(dir);
}

namespace {

const usv::Diagnostic* diagnostic(const usv::Diagnostics& all, const std::string& name) {
  for (const auto& d : all)
    if (d.name == name) return &d;
  return nullptr;
}

}  // namespace

TEST_CASE("the waves disturbance reports its kernel's instruction set as the host's and its sea as realised", "[waves]") {
  using About = usv::Diagnostic::About;
  const auto sea = make_waves({"waves.kernel_precision=single", "waves.frequency_bands=6", "waves.directions=4",
                               "waves.skip_tolerance=0.05"});
  const auto& waves = dynamic_cast<const WaveDisturbance&>(*sea);
  const usv::Diagnostics all = sea->diagnostics();
  REQUIRE(all.size() == 4);
  const auto* variant = diagnostic(all, "wave_kernel_instruction_set");
  REQUIRE(variant != nullptr);
  CHECK(variant->about == About::host);
  CHECK(std::get<std::string>(variant->value) == waves.kernel().variant());
  CHECK(WaveKernel::variant_supported(std::get<std::string>(variant->value)));
  const auto* precision = diagnostic(all, "wave_kernel_precision");
  REQUIRE(precision != nullptr);
  CHECK(precision->about == About::realisation);
  CHECK(std::get<std::string>(precision->value) == "single");
  const auto* components = diagnostic(all, "wave_components");
  const auto* active = diagnostic(all, "wave_active_components");
  REQUIRE(components != nullptr);
  REQUIRE(active != nullptr);
  CHECK(std::get<double>(components->value) == 24.0);  // 6 bands x 4 directions
  // The skip tolerance leaves out the weakest: fewer kept, as the kernel counts them.
  CHECK(std::get<double>(active->value) == static_cast<double>(waves.kernel().active_components()));
  CHECK(std::get<double>(active->value) < 24.0);
  CHECK(std::get<std::string>(diagnostic(make_waves({})->diagnostics(), "wave_kernel_precision")->value) == "double");
}
