#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tests/studies/child_process.hpp"
#include "tests/studies/cli_test_support.hpp"
#include "usvtrack/studies/reports/figures.hpp"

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

TEST_CASE("compare draws every figure of a comparison under waves, including the wave loads and the adaptive estimate") {
  const auto out = scratch_path("plot-compare");
  const auto r = run_cli("compare --config " + std::string(USVTRACK_SOURCE_DIR) +
                         "/configs/paper-5.2.ini --controllers adaptive-pt-ntsmc,ftsmc --set simulation.duration=4"
                         " --quiet --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  require_figures(out, {"trajectory", "errors", "sliding", "inputs", "wave_loads", "velocity", "adaptive"});
  // The title says what the figure shows: the whole of a 4 s run, not "the first 10 s".
  const std::string errors = read_text(out / "figures" / "errors.svg");
  CHECK_THAT(errors, Catch::Contains("whole run, 4 s") && !Catch::Contains("first 10"));
}

TEST_CASE("a sweep draws its metrics against each grid key, no wave loads without waves, and a colour bar beyond 10 runs") {
  const auto sweep = scratch_path("plot-sweep");
  const auto r = run_cli("sweep --config " + std::string(USVTRACK_SOURCE_DIR) +
                         "/configs/paper-5.1.ini --grid pt-ntsmc.predefined_time=0.6,0.8,1,1.2,1.4,1.6,1.8,2,2.2,2.4,2.6,"
                         "2.8 --set simulation.duration=3 --jobs 2 --quiet --out " + sweep.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  require_figures(sweep, {"trajectory", "errors", "sliding", "inputs", "velocity", "metrics_vs_predefined_time"});
  CHECK_FALSE(fs::exists(sweep / "figures" / "wave_loads.png"));  // the sinusoid of eq. (54), no waves
  CHECK_FALSE(fs::exists(sweep / "figures" / "adaptive.png"));    // no adaptive estimate
  // 12 runs: coloured by T with a colour bar, not 12 legend entries.
  const std::string errors = read_text(sweep / "figures" / "errors.svg");
  CHECK_THAT(errors, Catch::Contains("12 runs") && Catch::Contains("predefined_time") && !Catch::Contains("T = 2.8 s"));
  // The 3 s runs with T = 2.6 s and 2.8 s end before the hold time: marked as not settled.
  CHECK_THAT(read_text(sweep / "figures" / "metrics_vs_predefined_time.svg"), Catch::Contains("not settled"));

  const fs::path run = sweep / "runs" / "01";
  REQUIRE(run_plot(run) == 0);
  require_figures(run, {"trajectory", "errors", "inputs"});
}

TEST_CASE("montecarlo draws the histograms of IAE, the settling ECDF and the error envelope, and --no-figures none") {
  const auto mc = scratch_path("plot-montecarlo");
  const auto r = run_cli("montecarlo --config " + std::string(USVTRACK_SOURCE_DIR) +
                         "/configs/paper-5.2.ini --seeds 3 --set simulation.duration=4 --quiet --out " + mc.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  require_figures(mc, {"iae_histogram", "settling_ecdf", "error_envelope"});
  CHECK_THAT(read_text(mc / "figures" / "settling_ecdf.svg"), Catch::Contains("psi: 0 of 3 settled"));
  CHECK(fs::exists(mc / "envelope.csv"));
  const auto none = scratch_path("plot-montecarlo-none");
  REQUIRE(run_cli("montecarlo --no-figures --config " + std::string(USVTRACK_SOURCE_DIR) +
                  "/configs/paper-5.2.ini --seeds 2 --set simulation.duration=1 --quiet --out " + none.string())
              .status == 0);
  CHECK_FALSE(fs::exists(none / "figures"));
  const auto help = run_cli("montecarlo --help");
  CHECK_THAT(help.output, Catch::Contains("iae_histogram") && Catch::Contains("--no-figures"));
  CHECK_THAT(run_cli("sweep --help").output, Catch::Contains("metrics_vs_KEY"));
  CHECK_THAT(run_cli("compare --help").output, Catch::Contains("wave_loads under waves"));
}

TEST_CASE("a paired Saltelli ensemble draws its histograms, settling ECDFs, drawn-value scatter, paired reductions and Sobol bars") {
  const auto out = scratch_path("plot-ensemble");
  const auto r = run_cli("ensemble --config " + std::string(USVTRACK_SOURCE_DIR) +
                         "/configs/paper-5.2.ini --members 3 --design saltelli --vary 'initial.eta.x ~ uniform(-2, 0)'"
                         " --controllers 'pt-ntsmc,ftsmc[anti_windup=conditional]' --set simulation.duration=1"
                         " --set output.timeseries=false --quiet --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  require_figures(out, {"ensemble_iae", "ensemble_settling_ecdf", "ensemble_iae_vs_draws",
                        "paired_pt_ntsmc_vs_ftsmc_anti_windup_conditional", "sensitivity"});
  CHECK_THAT(read_text(out / "figures" / "paired_pt_ntsmc_vs_ftsmc_anti_windup_conditional.svg"),
             Catch::Contains("9 paired members"));
  CHECK_THAT(run_cli("ensemble --help").output, Catch::Contains("ensemble_settling_ecdf") && Catch::Contains("sensitivity"));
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

TEST_CASE("one run of plot.py draws several folders, each into its own figures/, and goes on past one it cannot draw") {
  const auto work = scratch_path("plot-several");
  const fs::path first = work / "first", empty = work / "empty", second = work / "second";
  for (const auto& [dir, T] : {std::pair{first, "1"}, std::pair{second, "2"}}) {
    const auto r = run_cli("run --config " + std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini --set pt-ntsmc.predefined_time=" +
                           T + " --set simulation.duration=2 --out " + dir.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  fs::create_directories(empty);  // neither study.json nor timeseries.csv
  const usv::PlottingTool tool = usv::find_plotting_tool(std::string(USVTRACK_SOURCE_DIR) + "/scripts/plot.py");
  REQUIRE(tool.available);
  // Two worker processes: the results still come back in the order of the folders.
  const auto results =
      usv::plot_folders(tool, {first.string(), empty.string(), second.string()}, (work / "plot.log").string(), 2);
  REQUIRE(results.size() == 3);
  CHECK(results[0].ok);
  CHECK_FALSE(results[1].ok);
  CHECK_THAT(results[1].message, Catch::Contains((empty / "figures" / "plot.log").string()));
  CHECK_THAT(read_text(empty / "figures" / "plot.log"), Catch::Contains("holds neither study.json nor timeseries.csv"));
  CHECK(results[2].ok);
  require_figures(first, {"trajectory", "errors", "sliding", "inputs", "velocity"});
  require_figures(second, {"trajectory", "errors", "sliding", "inputs", "velocity"});
  // Each folder's figures are its own: T = 1 s and T = 2 s mark their own predefined time.
  CHECK_THAT(read_text(first / "figures" / "errors.svg"), Catch::Contains("T=1") && !Catch::Contains("T=2"));
  CHECK_THAT(read_text(second / "figures" / "errors.svg"), Catch::Contains("T=2") && !Catch::Contains("T=1"));
  CHECK_THAT(read_text(first / "figures" / "plot.log"), Catch::EndsWith("plot.py: done\n"));
}

TEST_CASE("plot.py draws the same PNG of a folder alone as among several folders drawn by two workers") {
  const auto work = scratch_path("plot-same");
  const fs::path run = work / "run";
  REQUIRE(run_cli("run --config " + std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini --set simulation.duration=2 --out " +
                  run.string())
              .status == 0);
  const auto copy = work / "copy";
  fs::copy(run, copy, fs::copy_options::recursive);
  REQUIRE(run_plot(run) == 0);
  const usv::PlottingTool tool = usv::find_plotting_tool(std::string(USVTRACK_SOURCE_DIR) + "/scripts/plot.py");
  const fs::path other = work / "other";
  REQUIRE(run_cli("run --config " + std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.2.ini --set simulation.duration=1 --out " +
                  other.string())
              .status == 0);
  const auto results = usv::plot_folders(tool, {other.string(), copy.string()}, (work / "plot.log").string(), 2);
  REQUIRE(results.size() == 2);
  REQUIRE(results[1].ok);
  for (const char* name : {"trajectory", "errors", "sliding", "inputs", "velocity"}) {
    INFO(name);
    CHECK(read_text(run / "figures" / (std::string(name) + ".png")) == read_text(copy / "figures" / (std::string(name) + ".png")));
  }
}

TEST_CASE("plot.py refuses --out with several folders, a --log that is not a file name and a --jobs below 1 or without --log") {
  const auto work = scratch_path("plot-bad-args");
  fs::create_directories(work);
  const std::string script = std::string("/usr/bin/python3 ") + USVTRACK_SOURCE_DIR + "/scripts/plot.py ";
  const std::string log = (work / "out.log").string();
  CHECK(std::system((script + "--out " + work.string() + " a b > '" + log + "' 2>&1").c_str()) != 0);
  CHECK_THAT(read_text(log), Catch::Contains("--out takes one FOLDER (2 given)"));
  CHECK(std::system((script + "--log sub/plot.log a > '" + log + "' 2>&1").c_str()) != 0);
  CHECK_THAT(read_text(log), Catch::Contains("--log takes a file name"));
  CHECK(std::system((script + "--jobs 2 a b > '" + log + "' 2>&1").c_str()) != 0);
  CHECK_THAT(read_text(log), Catch::Contains("--jobs needs --log"));
  CHECK(std::system((script + "--log plot.log --jobs 0 a > '" + log + "' 2>&1").c_str()) != 0);
  CHECK_THAT(read_text(log), Catch::Contains("--jobs takes a whole number of 1 or more; got 0"));
}

namespace {

const std::string paper_51 = std::string(USVTRACK_SOURCE_DIR) + "/configs/paper-5.1.ini";

// A stand-in for scripts/plot.py: a Python file with the given body (sys, os and time imported;
// folder: the folder it is asked to draw, its last argument).
fs::path fake_plot_script(const std::string& name, const std::string& body) {
  const fs::path p = scratch_path(name + ".py");
  std::ofstream(p) << "import os, sys, time\nfolder = sys.argv[-1]\n" << body << "\n";
  return p;
}

Args quick_sweep(const fs::path& out, const fs::path& script) {
  return {"sweep", "--config", paper_51, "--controller", "pt-ntsmc", "--grid", "pt-ntsmc.predefined_time=1,2", "--set",
          "simulation.duration=0.5", "--set", "output.timeseries=false", "--quiet", "--plot-script", script.string(),
          "--out", out.string()};
}

// Whether pid is gone (or a zombie nobody reaps: dead all the same), waiting up to 5 s.
bool process_gone(pid_t pid) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < give_up) {
    if (::kill(pid, 0) != 0) return true;
    const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
    const std::size_t close = stat.rfind(')');
    if (close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z') return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_CASE("figures that cannot be drawn make the command exit with status 1, naming the script and why") {
  const fs::path failing = fake_plot_script("plot-fails", "print('cannot draw this')\nsys.exit(1)");
  const fs::path missing = scratch_path("no-such-plot.py");
  const fs::path log = scratch_path("figures-fail.log");
  for (const auto& [script, says] : {std::pair<fs::path, std::string>{failing, "exited with status 1"},
                                     {missing, "does not exist"}}) {
    const fs::path out = scratch_path("figures-fail-sweep");
    const Ended e = run_to_end(quick_sweep(out, script), log);
    INFO(e.output);
    CHECK(e.status == 1);
    CHECK(e.output.find(script.string()) != std::string::npos);
    CHECK(e.output.find(says) != std::string::npos);
    CHECK(fs::exists(out / "runs.csv"));  // the study itself is complete
  }
  // compare, and verify with plot_claims.py's stand-in.
  const fs::path out = scratch_path("figures-fail-compare");
  const Ended compared = run_to_end({"compare", "--config", paper_51, "--controllers", "pt-ntsmc,ftsmc", "--set",
                                     "simulation.duration=0.5", "--quiet", "--plot-script", failing.string(), "--out",
                                     out.string()},
                                    log);
  INFO(compared.output);
  CHECK(compared.status == 1);
  for (const fs::path& script : {failing, missing}) {
    const fs::path claims = scratch_path("figures-fail-verify");
    const Ended verified = run_to_end({"verify", "--config", paper_51, "--controller", "pt-ntsmc", "--set",
                                       "simulation.duration=0.5", "--plot-script", script.string(), "--out",
                                       claims.string()},
                                      log);
    INFO(verified.output);
    CHECK(verified.status == 1);
    CHECK(verified.output.find(script.string()) != std::string::npos);
    CHECK(fs::exists(claims / "claims.json"));
  }
}

TEST_CASE("two signals while the figures are drawn end the plotting script and what it forked before the CLI exits") {
  // The script forks a worker (as plot.py --jobs does); both record their pids and hang.
  const fs::path hang = fake_plot_script(
      "plot-hangs",
      "worker = os.fork()\n"
      "name = 'worker.pid' if worker == 0 else 'script.pid'\n"
      "with open(os.path.join(folder, name + '.tmp'), 'w') as f: f.write(str(os.getpid()) + '\\n')\n"
      "os.rename(os.path.join(folder, name + '.tmp'), os.path.join(folder, name))\n"
      "time.sleep(60)\n"
      "open(os.path.join(folder, 'drawn-after-the-end'), 'w').close()");
  for (const int signal : {SIGTERM, SIGINT}) {
    const fs::path out = scratch_path("figures-hang-" + std::to_string(signal)), log = scratch_path("figures-hang.log");
    const pid_t cli = spawn_cli(quick_sweep(out, hang), log);
    REQUIRE(cli > 0);
    REQUIRE(wait_for_path(cli, out / "script.pid"));
    REQUIRE(wait_for_path(cli, out / "worker.pid"));
    const pid_t script = std::stoi(read_text(out / "script.pid")), worker = std::stoi(read_text(out / "worker.pid"));
    ::kill(cli, signal);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    CHECK(::kill(script, 0) == 0);  // the first signal lets the figures go on
    ::kill(cli, signal);
    const Ended e = wait_for(cli, log);
    INFO(e.output);
    CHECK(e.exited);
    CHECK(e.status == 128 + signal);
    CHECK(process_gone(script));
    CHECK(process_gone(worker));
    CHECK_FALSE(fs::exists(out / "drawn-after-the-end"));
  }
}

TEST_CASE("an output folder whose relative name begins with '-' gets its figures") {
  const fs::path dir = scratch_path("dash-folders");
  fs::create_directories(dir);
  // The commands run in dir, given --out -dash: a relative path that reads like an option.
  struct InFolder {
    explicit InFolder(const fs::path& d) : before(fs::current_path()) { fs::current_path(d); }
    ~InFolder() { fs::current_path(before); }
    fs::path before;
  };
  CliResult swept, verified;
  {
    const InFolder in(dir);
    swept = run_cli("sweep --config " + paper_51 + " --controller pt-ntsmc --grid pt-ntsmc.predefined_time=1,2"
                    " --set simulation.duration=2 --quiet --out -dash");
    verified = run_cli("verify --config " + paper_51 + " --controller pt-ntsmc --set simulation.duration=2 --out -claims");
  }
  INFO(swept.output);
  CHECK(swept.status == 0);
  require_figures(dir / "-dash", {"trajectory", "errors"});
  INFO(verified.output);
  CHECK(verified.status == 0);
  CHECK(fs::exists(dir / "-claims" / "claims_V1.png"));
}
