#include "usvtrack/studies/claims/claims_report.hpp"

#include <cmath>
#include <cstdio>

#include "usvtrack/core/parameters.hpp"
#include "usvtrack/studies/storage/json_writer.hpp"

namespace usv {

std::string claim_number(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  // A value that rounds to zero is 0, whatever its sign ("-0" says nothing a reader can use).
  if (std::string(buf).find_first_of("123456789") == std::string::npos) return "0";
  return buf;
}

namespace {

std::string num(double v) { return claim_number(v); }

// A fact as text with every number in it rounded the same way ("2.863953597688812, 3.1" -> "2.864, 3.1").
std::string rounded_text(const std::string& text) {
  std::string out, token;
  auto flush = [&] {
    const bool numeric = !token.empty() && token.find_first_not_of("0123456789.eE+-") == std::string::npos &&
                         token.find_first_of("0123456789") != std::string::npos;
    const auto v = numeric ? parse_real(token) : std::nullopt;
    out += v ? num(*v) : token;
    token.clear();
  };
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '(' || c == ')') {
      flush();
      out += c;
    } else {
      token += c;
    }
  }
  flush();
  return out;
}

// A margin is a distance from the bound: an infinite one measures nothing (a run that did not
// settle has no margin), so it reads as unknown, like NaN.
bool margin_known(const ClaimResult& c) { return std::isfinite(c.margin); }

std::string pairs(const std::vector<std::pair<std::string, double>>& v) {
  std::string out;
  for (const auto& [k, x] : v) out += (out.empty() ? "" : ", ") + k + " = " + num(x);
  return out.empty() ? "-" : out;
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
  int counts[verdict_count] = {};
  for (const auto& c : claims) ++counts[static_cast<int>(c.verdict)];
  j.key("verdict_counts").begin_object();
  for (int v = 0; v < verdict_count; ++v) j.key(verdict_name(static_cast<Verdict>(v))).value(counts[v]);
  j.end_object();
  j.key("claims").begin_array();
  for (const auto& c : claims) {
    j.begin_object();
    j.key("name").value(c.name);
    j.key("statement").value(c.statement);
    j.key("inequality").value(c.inequality);
    j.key("equations").value(c.equations);
    j.key("measured").begin_object();
    for (const auto& [k, v] : c.measured) j.key(k).value(v);
    j.end_object();
    j.key("bound").begin_object();
    for (const auto& [k, v] : c.bound) j.key(k).value(v);
    j.end_object();
    j.key("verdict").value(verdict_name(c.verdict));
    j.key("margin").value(c.margin);  // NaN and infinities are written as null: unknown
    if (!c.margin_unit.empty()) j.key("margin_unit").value(c.margin_unit);
    j.key("time");
    c.time ? j.value(*c.time) : j.null();
    if (!c.tolerance.empty()) j.key("tolerance").value(c.tolerance);
    if (!c.note.empty()) j.key("note").value(c.note);
    if (c.confirmation) {
      const Confirmation& conf = *c.confirmation;
      j.key("confirmation").begin_object();
      j.key("conclusion").value(conf.conclusion);
      j.key("summary").value(conf.summary);
      j.key("rule").value(conf.rule);
      j.key("runs").begin_array();
      for (const auto& r : conf.runs) {
        j.begin_object();
        j.key("rtol").value(r.rtol);
        j.key("atol").value(r.atol);
        j.key("step").value(r.step);
        j.key("output_interval").value(r.output_interval);
        j.key("status").value(r.status);
        j.key("verdict");
        r.verdict ? j.value(std::string(verdict_name(*r.verdict))) : j.null();
        j.key("excess").value(r.excess);  // null when unknown
        j.end_object();
      }
      j.end_array();
      j.end_object();
    }
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void write_claims_markdown(std::ostream& out, const std::string& title, const ClaimsHeader& header,
                           const std::vector<ClaimResult>& claims) {
  out << "# " << title << "\n\n";
  for (const auto& [k, v] : header.facts) out << "- " << k << ": " << rounded_text(v) << "\n";
  for (const auto& [k, v] : header.numbers) out << "- " << k << ": " << num(v) << "\n";

  int counts[verdict_count] = {};
  for (const auto& c : claims) ++counts[static_cast<int>(c.verdict)];
  out << "\nVerdicts:";
  bool first = true;
  for (int v = 0; v < verdict_count; ++v) {
    if (!counts[v]) continue;
    out << (first ? " " : ", ") << counts[v] << " " << verdict_name(static_cast<Verdict>(v));
    first = false;
  }
  out << ".\n\n"
      << "The margin of a claim is its bound minus what was measured, in the unit shown: positive, the claim "
         "holds with that much room; negative, it is violated by that much (at the time shown); \"-\", not known (a run that did not settle "
         "is late by an amount it does not show). \"holds "
         "vacuously\": it held, but in a form that said nothing on this run; \"not exercised\": what it speaks of "
         "never happened, so it was not tested; \"numerical\": violated in the run as asked, but the excess "
         "shrinks or vanishes as the run is repeated at tighter solver settings (its confirmation shows each).\n\n";
  out << "| claim | verdict | margin | at t (s) |\n|---|---|---|---|\n";
  for (const auto& c : claims)
    out << "| [" << cell(c.name) << "](#" << c.name << ") | **" << verdict_name(c.verdict) << "** | "
        << (margin_known(c) ? num(c.margin) : std::string("-"))
        << (c.margin_unit.empty() || !margin_known(c) ? std::string() : " " + cell(c.margin_unit))
        << " | " << (c.time ? num(*c.time) : "-") << " |\n";
  for (const auto& c : claims) {
    out << "\n<a id=\"" << c.name << "\"></a>\n### " << c.name << ": " << verdict_name(c.verdict) << "\n\n";
    out << "- Claim: " << c.statement << (c.equations.empty() ? "" : " (eqs. " + c.equations + ")") << ".\n";
    if (!c.inequality.empty()) out << "- Checked: " << c.inequality << ".\n";
    out << "- Measured: " << pairs(c.measured) << ".\n";
    out << "- Bound: " << pairs(c.bound) << ".\n";
    if (margin_known(c))
      out << "- Margin: " << num(c.margin) << (c.margin_unit.empty() ? "" : " " + c.margin_unit)
          << (c.time ? " at t = " + num(*c.time) + " s" : "") << ".\n";
    if (!c.tolerance.empty()) out << "- Tolerance: " << rounded_text(c.tolerance) << ".\n";
    if (!c.note.empty()) out << "- Note: " << rounded_text(c.note) << ".\n";
    if (c.confirmation) {
      out << "- Confirmation (" << c.confirmation->rule << "):\n";
      for (const auto& r : c.confirmation->runs)
        out << "  - rtol " << num(r.rtol) << ", atol " << num(r.atol) << ", step " << num(r.step) << " s, output every "
            << num(r.output_interval) << " s: "
            << (r.verdict ? std::string(verdict_name(*r.verdict)) + ", excess " + num(r.excess) : r.status) << "\n";
    }
  }
  if (!header.notes.empty()) {
    out << "\n## Notes\n\n";
    for (const auto& n : header.notes) out << "- " << rounded_text(n) << "\n";
  }
}

}  // namespace usv
