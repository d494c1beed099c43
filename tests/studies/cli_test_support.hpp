#pragma once
// Runs the built usvtrack binary and captures its exit status and combined output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace usv::testing {

struct CliResult {
  int status = -1;
  std::string output;
};

// Runs a shell command line, its stderr with its stdout.
inline CliResult run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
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

inline CliResult run_cli(const std::string& args) { return run_command(std::string(USVTRACK_CLI) + " " + args); }

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The records of a CSV text as RFC 4180 has them (studies/storage/csv_text.hpp): a quoted cell
// may hold ',', '""' (one quote) and line breaks; records end with LF or CRLF.
inline std::vector<std::vector<std::string>> csv_records(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record(1);
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c != '"') record.back() += c;
      else if (i + 1 < text.size() && text[i + 1] == '"') record.back() += text[++i];
      else quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.emplace_back();
    } else if (c == '\n') {
      records.push_back(std::move(record));
      record.assign(1, std::string());
      any = false;
    } else if (c != '\r') {
      record.back() += c;
    }
  }
  if (any) records.push_back(std::move(record));
  return records;
}

// The cells of one line of a usvtrack CSV table (a record without a quoted line break).
inline std::vector<std::string> split_cells(const std::string& line) {
  auto records = csv_records(line);
  return records.empty() ? std::vector<std::string>(1) : records.front();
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
  auto records = csv_records(read_text(p));
  if (records.empty()) return t;
  t.header = std::move(records.front());
  t.rows.assign(std::make_move_iterator(records.begin() + 1), std::make_move_iterator(records.end()));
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
