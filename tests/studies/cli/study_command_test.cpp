#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tests/studies/cli_test_support.hpp"

using namespace usv::testing;
namespace fs = std::filesystem;

namespace {

// A config that can be read once: a named pipe whose one writer gives the config's text once. A
// command that opened it a second time would wait for a writer for ever (the timeout ends it).
struct ConfigReadOnce {
  fs::path path;
  std::thread writer;
  ConfigReadOnce(const std::string& name, const std::string& source) : path(scratch_path(name)) {
    REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
    writer = std::thread([this, source] {
      std::ofstream out(path);  // blocks until the command opens the pipe
      out << read_text(source);
    });
  }
  ~ConfigReadOnce() {
    // A reader that never waits lets the writer go when the command never opened the pipe.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    if (writer.joinable()) writer.join();
    if (fd >= 0) ::close(fd);
    fs::remove(path);
  }
};

CliResult run_shell(const std::string& command) {
  CliResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace

TEST_CASE("each study command reads its config once: a config that can be read only once is enough") {
  const std::string paper51 = USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini";
  const std::string paper52 = USVTRACK_SOURCE_DIR "/configs/paper-5.2.ini";
  const std::string common = " --no-figures --quiet --jobs 1 --set simulation.duration=0.2 --set output.timeseries=false";
  struct Case {
    std::string name, config, arguments, table;
  };
  for (const Case& c :
       {Case{"compare", paper51, "compare --controllers pt-ntsmc,ftsmc", "metrics.csv"},
        Case{"sweep", paper51, "sweep --controller pt-ntsmc --grid pt-ntsmc.predefined_time=1,2", "runs.csv"},
        Case{"montecarlo", paper52, "montecarlo --seeds 2", "statistics.csv"}}) {
    INFO(c.name);
    const fs::path out = scratch_path("read-once-" + c.name);
    CliResult r;
    {
      ConfigReadOnce config("read-once-" + c.name + ".ini", c.config);
      r = run_shell("timeout 60 " + std::string(USVTRACK_CLI) + " " + c.arguments + common + " --config " +
                    config.path.string() + " --out " + out.string());
    }
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK(fs::exists(out / c.table));
  }
}
