#include "usvtrack/studies/reports/error_envelope.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/reports/metrics_table.hpp"

namespace usv {

namespace {

// t,e_x,e_y,e_psi
bool parse_row(const std::string& line, std::array<double, 4>& out) {
  const char* p = line.data();
  const char* end = line.data() + line.size();
  for (int k = 0; k < 4; ++k) {
    const auto r = std::from_chars(p, end, out[k]);
    if (r.ec != std::errc()) return false;
    p = r.ptr;
    if (k < 3) {
      if (p == end || *p != ',') return false;
      ++p;
    }
  }
  return p == end;
}

}  // namespace

bool ErrorEnvelope::add_file(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line != "t,e_x,e_y,e_psi") return false;
  std::vector<std::array<double, 4>> values;
  while (std::getline(in, line)) {
    std::array<double, 4> v{};
    if (!parse_row(line, v)) return false;
    values.push_back(v);
  }
  for (std::size_t k = 0; k < values.size() && k < rows_.size(); ++k)
    if (std::abs(values[k][0] - rows_[k].t) > 1e-9 * std::max(1.0, std::abs(rows_[k].t))) return false;
  if (values.size() > rows_.size()) rows_.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    Row& r = rows_[k];
    r.t = values[k][0];
    ++r.n;
    for (int i = 0; i < 3; ++i) {
      const double e = values[k][i + 1];
      const double delta = e - r.mean[i];  // Welford: one pass, no cancellation
      r.mean[i] += delta / static_cast<double>(r.n);
      r.m2[i] += delta * (e - r.mean[i]);
      r.min[i] = r.n == 1 ? e : std::min(r.min[i], e);
      r.max[i] = r.n == 1 ? e : std::max(r.max[i], e);
      r.abs_max[i] = std::max(r.abs_max[i], std::abs(e));
    }
  }
  ++runs_;
  return true;
}

std::string ErrorEnvelope::csv() const {
  static const char* const dofs[3] = {"x", "y", "psi"};
  std::vector<std::string> header{"t", "runs"};
  for (const char* d : dofs)
    for (const char* what : {"mean", "std", "min", "max"}) header.push_back(std::string("e_") + d + "_" + what);
  for (const char* d : dofs) header.push_back(std::string("abs_e_") + d + "_max");
  std::string out = csv_line(header);
  for (const Row& r : rows_) {
    std::vector<std::string> row{format_real(r.t), std::to_string(r.n)};
    for (int i = 0; i < 3; ++i) {
      row.push_back(format_real(r.mean[i]));
      row.push_back(r.n > 1 ? format_real(std::sqrt(r.m2[i] / static_cast<double>(r.n - 1))) : std::string());
      row.push_back(format_real(r.min[i]));
      row.push_back(format_real(r.max[i]));
    }
    for (int i = 0; i < 3; ++i) row.push_back(format_real(r.abs_max[i]));
    out += csv_line(row);
  }
  return out;
}

}  // namespace usv
