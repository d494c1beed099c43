#pragma once
// Runs the built usvtrack binary and captures its exit status and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace usv::testing {

struct CliResult {
  int status = -1;
  std::string output;
};

inline CliResult run_cli(const std::string& args) {
  const std::string cmd = std::string(USVTRACK_CLI) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, unique scratch path (not created).
inline std::filesystem::path scratch_path(const std::string& name) {
  const auto base = std::filesystem::temp_directory_path() / ("usvtrack-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(base);
  const auto p = base / name;
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace usv::testing
