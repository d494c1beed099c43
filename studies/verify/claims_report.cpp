#include "studies/verify/claims_report.hpp"

#include <cmath>

#include "core/parameters.hpp"
#include "studies/json_writer.hpp"

namespace usv {

namespace {
std::string num(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string pairs(const std::vector<std::pair<std::string, double>>& v) {
  std::string out;
  for (const auto& [k, x] : v) out += (out.empty() ? "" : "<br>") + k + " = " + num(x);
  return out;
}
std::string cell(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}
}  // namespace

void write_claims_json(std::ostream& out, const ClaimsHeader& header, const std::vector<ClaimResult>& claims) {
  JsonWriter j(out);
  j.begin_object();
  for (const auto& [k, v] : header.facts) j.key(k).value(v);
  for (const auto& [k, v] : header.numbers) j.key(k).value(v);
  int counts[5] = {0, 0, 0, 0, 0};
  for (const auto& c : claims) ++counts[static_cast<int>(c.verdict)];
  j.key("verdict_counts").begin_object();
  for (int v = 0; v < 5; ++v) j.key(verdict_name(static_cast<Verdict>(v))).value(counts[v]);
  j.end_object();
  j.key("claims").begin_array();
  for (const auto& c : claims) {
    j.begin_object();
    j.key("name").value(c.name);
    j.key("statement").value(c.statement);
    j.key("equations").value(c.equations);
    j.key("measured").begin_object();
    for (const auto& [k, v] : c.measured) j.key(k).value(v);
    j.end_object();
    j.key("bound").begin_object();
    for (const auto& [k, v] : c.bound) j.key(k).value(v);
    j.end_object();
    j.key("verdict").value(verdict_name(c.verdict));
    j.key("margin").value(c.margin);  // NaN is written as null
    if (!c.margin_unit.empty()) j.key("margin_unit").value(c.margin_unit);
    j.key("time");
    c.time ? j.value(*c.time) : j.null();
    if (!c.tolerance.empty()) j.key("tolerance").value(c.tolerance);
    if (!c.note.empty()) j.key("note").value(c.note);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void write_claims_markdown(std::ostream& out, const std::string& title, const ClaimsHeader& header,
                           const std::vector<ClaimResult>& claims) {
  out << "# " << title << "\n\n";
  for (const auto& [k, v] : header.facts) out << "- " << k << ": " << v << "\n";
  for (const auto& [k, v] : header.numbers) out << "- " << k << ": " << num(v) << "\n";
  out << "\n| claim | eqs. | measured | bound | verdict | margin | at t | tolerance / note |\n";
  out << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : claims) {
    std::string tn = c.tolerance;
    if (!c.note.empty()) tn += (tn.empty() ? "" : "; ") + c.note;
    out << "| " << cell(c.name) << " | " << cell(c.equations) << " | " << cell(pairs(c.measured)) << " | "
        << cell(pairs(c.bound)) << " | **" << verdict_name(c.verdict) << "** | " << num(c.margin)
        << (c.margin_unit.empty() ? std::string() : std::string(" ").append(cell(c.margin_unit))) << " | " << (c.time ? num(*c.time) : "-")
        << " | " << cell(tn) << " |\n";
  }
  if (!header.notes.empty()) {
    out << "\n";
    for (const auto& n : header.notes) out << "- " << n << "\n";
  }
}

}  // namespace usv
