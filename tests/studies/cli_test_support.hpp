#pragma once
// Runs the built usvtrack binary and captures its exit status and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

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

// The cells of a line of a usvtrack CSV table (which never quotes: docs/OUTPUTS.md).
inline std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == ',') cells.emplace_back();
    else if (c != '\r') cells.back() += c;
  }
  return cells;
}

// A CSV table read by column name.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
  const std::string& cell(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }
  double number(std::size_t row, const std::string& name) const { return std::stod(cell(row, name)); }
};

inline CsvTable read_csv_table(const std::filesystem::path& p) {
  CsvTable t;
  std::istringstream in(read_text(p));
  std::string line;
  if (std::getline(in, line)) t.header = split_cells(line);
  while (std::getline(in, line)) t.rows.push_back(split_cells(line));
  return t;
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
