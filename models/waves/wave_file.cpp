#include "usvtrack/models/waves/wave_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/types.hpp"

namespace usv::waves {

namespace {

constexpr const char* header = "i,j,omega,theta,amplitude,phase";
constexpr const char* column_names[] = {"i", "j", "omega", "theta", "amplitude", "phase"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}


}  // namespace

std::size_t wave_file_size_bound(std::size_t components, const std::string& comment) {
  // The comment's lines each gain "# " and a line end; then the unit line, the count and the header.
  const std::size_t comment_lines = static_cast<std::size_t>(std::count(comment.begin(), comment.end(), '\n')) + 1;
  return comment.size() + 3 * comment_lines + 256 + components * wave_file_row_max_bytes;
}

void write_wave_file(const std::string& path, const WaveRealization& r, const std::string& comment) {
  std::ostringstream o;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) o << "# " << line << "\n";
  o << "# omega in rad/s, theta in rad (direction the component travels to, earth frame), amplitude in m, phase in rad\n";
  o << "# components: " << r.size() << "\n";
  o << header << "\n";
  for (std::size_t c = 0; c < r.size(); ++c)
    o << r.band[c] << ',' << r.direction[c] << ',' << format_real(r.omega[c]) << ',' << format_real(r.theta[c]) << ','
      << format_real(r.amplitude[c]) << ',' << format_real(r.phase[c]) << "\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError("wave file '" + printable(path, 400) + "': cannot be written");
    out << o.str();
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw ConfigError("wave file '" + printable(path, 400) + "': writing failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw ConfigError("wave file '" + printable(path, 400) + "': cannot be moved into place");
  }
}

WaveRealization read_wave_file(const std::string& path) {
  const std::string allowed = std::string("a CSV file (") + header + ")";
  return parse_wave_file(read_input_file(path, {"wave file", allowed, wave_file_max_bytes, ""}), path);
}

WaveRealization parse_wave_file(const std::string& text, const std::string& path) {
  auto fail = [&](long line, int column, const std::string& what) -> ConfigError {
    std::string where = "wave file '" + path + "', line " + std::to_string(line);
    if (column > 0) where += ", column " + std::to_string(column) + " (" + column_names[column - 1] + ")";
    return ConfigError(where + ": " + what);
  };

  WaveRealization r;
  bool have_header = false;
  long number = 0;
  long declared = -1;  // from a "# components: N" line, when present: detects truncation
  for (const std::string& line : split_lines(text)) {  // LF, CR LF or CR; a byte-order mark skipped
    ++number;
    const std::string t = trim(line);
    if (t.rfind("# components:", 0) == 0) {
      const std::string n = trim(t.substr(13));
      const auto res = std::from_chars(n.data(), n.data() + n.size(), declared);
      if (res.ec != std::errc() || res.ptr != n.data() + n.size() || declared < 0)
        throw fail(number, 0, "malformed component count '" + printable(n) + "'; allowed: a whole number >= 0");
      continue;
    }
    if (t.empty() || t[0] == '#') continue;
    if (!have_header) {
      if (t != header)
        throw fail(number, 0, "expected the header '" + std::string(header) + "', found '" + printable(t) + "'");
      have_header = true;
      continue;
    }
    const auto cells = split(line);
    if (cells.size() != 6)
      throw fail(number, 0, "expected 6 comma-separated cells (" + std::string(header) + "), found " +
                                std::to_string(cells.size()) + " in '" + printable(t) + "'");
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const std::string cell = trim(cells[k]);
      const char* first = cell.data();
      const char* last = first + cell.size();
      const auto res = std::from_chars(first, last, v[k]);
      if (cell.empty() || res.ec != std::errc() || res.ptr != last)
        throw fail(number, k + 1, "'" + printable(cell) + "' is not a number");
      if (!std::isfinite(v[k])) throw fail(number, k + 1, "'" + printable(cell) + "' is not a finite number");
    }
    for (int k = 0; k < 2; ++k)
      if (v[k] < 0.0 || v[k] != std::floor(v[k]) || v[k] > 1e9)
        throw fail(number, k + 1, "an index must be a whole number >= 0, got '" + printable(trim(cells[k])) + "'");
    auto got = [&](int k) { return ", got '" + printable(trim(cells[k])) + "'"; };
    if (v[2] < 0.0) throw fail(number, 3, "omega must be >= 0 rad/s" + got(2));
    if (!(v[3] >= 0.0 && v[3] < 2.0 * pi)) throw fail(number, 4, "theta must lie in [0, 2 pi) rad" + got(3));
    if (v[4] < 0.0) throw fail(number, 5, "the amplitude must be >= 0 m" + got(4));
    if (!(v[5] >= 0.0 && v[5] < 2.0 * pi)) throw fail(number, 6, "the phase must lie in [0, 2 pi) rad" + got(5));
    if (r.size() == max_wave_components)
      throw fail(number, 0, "more than " + std::to_string(max_wave_components) +
                                " components; allowed: at most that many (the memory of the realization)");
    r.push(static_cast<int>(v[0]), static_cast<int>(v[1]), v[2], v[3], v[4], v[5]);
  }
  if (!have_header) throw fail(number, 0, "no header '" + std::string(header) + "' found (empty or truncated file)");
  if (r.size() == 0) throw fail(number, 0, "no components after the header (truncated file)");
  if (declared >= 0 && static_cast<long>(r.size()) != declared)
    throw fail(number, 0, "the file declares " + std::to_string(declared) + " components but holds " +
                              std::to_string(r.size()) + " (truncated file?)");
  return r;
}

}  // namespace usv::waves
