#include "usvtrack/models/thruster_layout.hpp"

#include <cmath>
#include <set>

#include <Eigen/Dense>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/input_file.hpp"
#include "usvtrack/core/names.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace {

constexpr const char* header = "name,type,x,y,angle,force_min,force_max,force_rate,angle_rate,weight";
constexpr const char* column_names[] = {"name",      "type",      "x",          "y",          "angle",
                                        "force_min", "force_max", "force_rate", "angle_rate", "weight"};
constexpr int columns = 10;

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

Vec3 fixed_thruster_column(double x, double y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c, s, x * s - y * c};
}

ThrusterLayout parse_thruster_layout(const std::string& text, const std::string& path) {
  auto fail = [&](long line, int column, const std::string& what) -> ConfigError {
    std::string where = "thruster layout '" + printable(path, 400) + "'";
    if (line > 0) where += ", line " + std::to_string(line);
    if (column > 0) where += ", column " + std::to_string(column) + " (" + column_names[column - 1] + ")";
    return ConfigError(where + ": " + what);
  };

  ThrusterLayout layout;
  std::set<std::string> names;
  bool have_header = false;
  long number = 0;
  for (const std::string& line : split_lines(text)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!have_header) {
      if (t != header)
        throw fail(number, 0, "expected the header '" + std::string(header) + "', found '" + printable(t) + "'");
      have_header = true;
      continue;
    }
    const auto cells = split_cells(t);
    if (cells.size() != columns)
      throw fail(number, 0, "expected " + std::to_string(columns) + " comma-separated cells (" + header +
                                "), found " + std::to_string(cells.size()) + " in '" + printable(t) + "'");
    if (layout.size() == max_thrusters)
      throw fail(number, 0, "more than " + std::to_string(max_thrusters) + " thrusters; allowed: at most that many");
    Thruster th;
    th.name = cells[0];
    if (const std::string problem = name_problem(th.name); !problem.empty())
      throw fail(number, 1, "the name '" + printable(th.name) + "' is not allowed: " + problem + "; allowed: " +
                                name_rule());
    if (!names.insert(th.name).second) throw fail(number, 1, "the name '" + th.name + "' is given twice");
    if (cells[1] == "fixed")
      th.type = ThrusterType::fixed;
    else if (cells[1] == "azimuth")
      th.type = ThrusterType::azimuth;
    else
      throw fail(number, 2, "unknown type '" + printable(cells[1]) + "'; allowed: fixed, azimuth");
    const bool azimuth = th.type == ThrusterType::azimuth;
    // Column k as a finite number, or fallback when the cell is empty and one is allowed.
    auto number_at = [&](int k, const double* fallback) -> double {
      const std::string& cell = cells[k];
      if (cell.empty() && fallback) return *fallback;
      const auto v = parse_real(cell);
      if (!v)
        throw fail(number, k + 1, "'" + printable(cell) + "' is not a finite number" +
                                      (fallback ? " (or empty for the default)" : ""));
      return *v;
    };
    const double none = std::numeric_limits<double>::infinity(), one = 1.0;
    th.x = number_at(2, nullptr);
    th.y = number_at(3, nullptr);
    th.angle = number_at(4, nullptr) * pi / 180.0;
    th.force_min = number_at(5, nullptr);
    th.force_max = number_at(6, nullptr);
    th.force_rate = number_at(7, &none);
    th.angle_rate = number_at(8, &none);
    th.weight = number_at(9, &one);
    if (azimuth && th.force_min != 0.0)
      throw fail(number, 6, "an azimuth thruster's force is a magnitude: force_min must be 0, got '" + cells[5] + "'");
    if (!(th.force_max > th.force_min))
      throw fail(number, 7, "force_max must be above force_min (" + cells[5] + "), got '" + cells[6] + "'");
    if (!(th.force_rate > 0.0)) throw fail(number, 8, "force_rate must be > 0 N/s (or empty: none), got '" + cells[7] + "'");
    if (!azimuth && !cells[8].empty())
      throw fail(number, 9, "a fixed thruster does not turn: leave angle_rate empty, got '" + cells[8] + "'");
    if (!(th.angle_rate > 0.0))
      throw fail(number, 9, "angle_rate must be > 0 deg/s (or empty: none), got '" + cells[8] + "'");
    th.angle_rate *= pi / 180.0;
    if (!(th.weight > 0.0)) throw fail(number, 10, "weight must be > 0 (or empty: 1), got '" + cells[9] + "'");
    layout.push_back(std::move(th));
  }
  if (!have_header) throw fail(0, 0, "no header '" + std::string(header) + "' found (an empty file?)");
  if (layout.empty()) throw fail(0, 0, "no thruster after the header; allowed: 1 to " + std::to_string(max_thrusters));

  // Fully actuated: the columns of B span (X, Y, N).
  Eigen::Matrix<double, 3, Eigen::Dynamic> b(3, 0);
  for (const Thruster& th : layout) {
    if (th.type == ThrusterType::fixed) {
      b.conservativeResize(3, b.cols() + 1);
      b.col(b.cols() - 1) = fixed_thruster_column(th.x, th.y, th.angle);
    } else {
      b.conservativeResize(3, b.cols() + 2);
      b.col(b.cols() - 2) = Vec3(1.0, 0.0, -th.y);
      b.col(b.cols() - 1) = Vec3(0.0, 1.0, th.x);
    }
  }
  Eigen::FullPivLU<Eigen::Matrix<double, 3, Eigen::Dynamic>> lu(b);
  if (lu.rank() < 3)
    throw fail(0, 0, "the thrusters span only " + std::to_string(lu.rank()) +
                         " of the directions (X, Y, N) (their configuration matrix B has rank " +
                         std::to_string(lu.rank()) + "); allowed: a layout that can push and turn in every direction");
  return layout;
}

ThrusterLayout read_thruster_layout(const std::string& path) {
  return parse_thruster_layout(
      read_input_file(path, {"thruster layout", std::string("a CSV file (") + header + ")", thruster_file_max_bytes, ""}),
      path);
}

}  // namespace usv
