#include "usvtrack/studies/claims/claim_formula.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <set>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/core/text.hpp"

namespace usv {

namespace claim_ast {

enum class Kind {
  // numbers
  number,
  name,
  negate,
  add,
  subtract,
  multiply,
  divide,
  abs,
  sqrt,
  min,
  max,
  // formulas
  at_most,   // args[0] <= args[1]
  at_least,  // args[0] >= args[1]
  negation,
  conjunction,
  disjunction,
  implication,
  always,
  eventually
};

struct Node {
  Kind kind = Kind::number;
  double number = 0.0;
  std::string name;
  std::vector<std::shared_ptr<const Node>> args;
  std::shared_ptr<const Node> from, to;  // a window's bounds; null: [0, inf)
};

bool is_formula(Kind k) { return k >= Kind::at_most; }

}  // namespace claim_ast

namespace {

using claim_ast::Kind;
using claim_ast::Node;
using NodePtr = std::shared_ptr<const Node>;

constexpr double infinity = std::numeric_limits<double>::infinity();

// ---- tokens ------------------------------------------------------------------------------------

enum class Tok { number, name, quoted, symbol, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;
  double number = 0.0;
  std::size_t position = 0;  // 1-based character of the text
};

struct ParseError {
  std::size_t position;
  std::string expected, found;
};

std::string describe(const Token& t) {
  if (t.kind == Tok::end) return "the end of the claim";
  if (t.kind == Tok::quoted) return "'\"" + t.text + "\"'";
  return "'" + t.text + "'";
}

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token t;
    t.position = i + 1;
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && i + 1 < text.size() &&
                                                        std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      const char* begin = text.c_str() + i;
      char* end = nullptr;
      t.number = std::strtod(begin, &end);
      t.kind = Tok::number;
      t.text.assign(begin, static_cast<const char*>(end));
      i += static_cast<std::size_t>(end - begin);
      // "1e" or "2abc": a number runs into a name
      if (i < text.size() && name_char(text[i]))
        throw ParseError{t.position, "a number", "'" + t.text + text[i] + "'"};
    } else if (name_start(c)) {
      std::size_t j = i;
      while (j < text.size() && name_char(text[j])) ++j;
      t.kind = Tok::name;
      t.text = text.substr(i, j - i);
      i = j;
    } else if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string::npos) throw ParseError{t.position, "a closing '\"' of the quoted name", "the end of the claim"};
      t.kind = Tok::quoted;
      t.text = text.substr(i + 1, close - i - 1);
      if (t.text.empty()) throw ParseError{t.position, "a name between the quotes", "'\"\"'"};
      i = close + 1;
    } else if ((c == '<' || c == '>') && i + 1 < text.size() && text[i + 1] == '=') {
      t.kind = Tok::symbol;
      t.text = text.substr(i, 2);
      i += 2;
    } else if (std::string("()[],+-*/<>").find(c) != std::string::npos) {
      t.kind = Tok::symbol;
      t.text = std::string(1, c);
      ++i;
    } else {
      throw ParseError{t.position, "a signal, a number, an operator or a parenthesis",
                       "'" + printable(std::string(1, c)) + "'"};
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.position = text.size() + 1;
  out.push_back(end);
  return out;
}

// ---- parser ------------------------------------------------------------------------------------

// One precedence ladder for formulas and numbers; each level checks the kinds of its operands, so a
// number where a formula is wanted (and the reverse) is refused where it stands.
class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  NodePtr parse() {
    NodePtr f = implication();
    if (!claim_ast::is_formula(f->kind))
      fail("a comparison (<=, <, >=, >) after the expression");
    if (peek().kind != Tok::end) fail("'and', 'or', 'implies' or the end of the claim");
    return f;
  }

  std::vector<std::string> signal_names, window_names;

 private:
  const Token& peek() const { return tokens_[pos_]; }
  bool is_symbol(const char* s) const { return peek().kind == Tok::symbol && peek().text == s; }
  bool is_keyword(const char* s) const { return peek().kind == Tok::name && peek().text == s; }
  [[noreturn]] void fail(const std::string& expected) const { throw ParseError{peek().position, expected, describe(peek())}; }
  void expect_symbol(const char* s, const std::string& expected) {
    if (!is_symbol(s)) fail(expected);
    ++pos_;
  }

  static NodePtr node(Kind k, std::vector<NodePtr> args = {}) {
    auto n = std::make_shared<Node>();
    n->kind = k;
    n->args = std::move(args);
    return n;
  }

  NodePtr formula_operand(NodePtr n, const char* after) {
    if (!claim_ast::is_formula(n->kind))
      fail(std::string("a comparison (<=, <, >=, >) after the expression") + after);
    return n;
  }

  NodePtr implication() {
    NodePtr lhs = disjunction();
    if (!is_keyword("implies")) return lhs;
    formula_operand(lhs, " before 'implies'");
    ++pos_;
    NodePtr rhs = formula_operand(implication(), "");
    return node(Kind::implication, {lhs, rhs});
  }

  NodePtr disjunction() {
    NodePtr lhs = conjunction();
    while (is_keyword("or")) {
      formula_operand(lhs, " before 'or'");
      ++pos_;
      lhs = node(Kind::disjunction, {lhs, formula_operand(conjunction(), "")});
    }
    return lhs;
  }

  NodePtr conjunction() {
    NodePtr lhs = prefixed();
    while (is_keyword("and")) {
      formula_operand(lhs, " before 'and'");
      ++pos_;
      lhs = node(Kind::conjunction, {lhs, formula_operand(prefixed(), "")});
    }
    return lhs;
  }

  // not, always, eventually: tighter than and/or, looser than a comparison.
  NodePtr prefixed() {
    if (is_keyword("not")) {
      ++pos_;
      return node(Kind::negation, {formula_operand(prefixed(), "")});
    }
    if (is_keyword("always") || is_keyword("eventually")) {
      const Kind k = peek().text == "always" ? Kind::always : Kind::eventually;
      ++pos_;
      auto n = std::make_shared<Node>();
      n->kind = k;
      if (is_symbol("[")) {
        ++pos_;
        window_ = true;
        n->from = number_operand(sum(), "a bound of the window");
        expect_symbol(",", "',' between the window's bounds");
        n->to = number_operand(sum(), "a bound of the window");
        window_ = false;
        expect_symbol("]", "']' after the window's bounds");
      }
      n->args = {formula_operand(prefixed(), "")};
      return n;
    }
    return comparison();
  }

  NodePtr number_operand(NodePtr n, const char* what) {
    if (claim_ast::is_formula(n->kind)) fail(std::string(what) + " (a number), not a formula");
    return n;
  }

  NodePtr comparison() {
    NodePtr lhs = sum();
    if (claim_ast::is_formula(lhs->kind)) return lhs;  // a formula in parentheses
    for (const char* op : {"<=", "<", ">=", ">"})
      if (is_symbol(op)) {
        ++pos_;
        NodePtr rhs = number_operand(sum(), "the right side of the comparison");
        const bool at_most = op[0] == '<';
        return node(at_most ? Kind::at_most : Kind::at_least, {lhs, rhs});
      }
    return lhs;  // a number: the level above refuses it, naming what follows
  }

  NodePtr sum() {
    NodePtr lhs = product();
    while (is_symbol("+") || is_symbol("-")) {
      const Kind k = peek().text == "+" ? Kind::add : Kind::subtract;
      number_operand(lhs, "a number before '+' or '-'");
      ++pos_;
      lhs = node(k, {lhs, number_operand(product(), "a number after '+' or '-'")});
    }
    return lhs;
  }

  NodePtr product() {
    NodePtr lhs = factor();
    while (is_symbol("*") || is_symbol("/")) {
      const Kind k = peek().text == "*" ? Kind::multiply : Kind::divide;
      number_operand(lhs, "a number before '*' or '/'");
      ++pos_;
      lhs = node(k, {lhs, number_operand(factor(), "a number after '*' or '/'")});
    }
    return lhs;
  }

  NodePtr factor() {
    const Token& t = peek();
    if (is_symbol("-")) {
      ++pos_;
      return node(Kind::negate, {number_operand(factor(), "a number after '-'")});
    }
    if (is_symbol("(")) {
      ++pos_;
      const bool in_window = window_;
      NodePtr inner = implication();
      window_ = in_window;
      expect_symbol(")", "')'");
      return inner;
    }
    if (t.kind == Tok::number) {
      ++pos_;
      auto n = std::make_shared<Node>();
      n->number = t.number;
      return n;
    }
    if (t.kind == Tok::name && (t.text == "and" || t.text == "or" || t.text == "not" || t.text == "implies" ||
                                t.text == "always" || t.text == "eventually"))
      fail("a signal, a number or '('");
    if (t.kind == Tok::name || t.kind == Tok::quoted) {
      const std::string name = t.text;
      ++pos_;
      if (t.kind == Tok::name && is_symbol("(")) return function(name);
      if (t.kind == Tok::name && name == "inf") {
        auto n = std::make_shared<Node>();
        n->number = infinity;
        return n;
      }
      auto n = std::make_shared<Node>();
      n->kind = Kind::name;
      n->name = name;
      auto& list = window_ ? window_names : signal_names;
      if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
      return n;
    }
    fail("a signal, a number or '('");
  }

  NodePtr function(const std::string& name) {
    std::size_t arity = 0;
    Kind k = Kind::abs;
    if (name == "abs") k = Kind::abs, arity = 1;
    else if (name == "sqrt") k = Kind::sqrt, arity = 1;
    else if (name == "min") k = Kind::min, arity = 2;
    else if (name == "max") k = Kind::max, arity = 2;
    else {
      --pos_;
      fail("a function abs, sqrt, min or max");
    }
    ++pos_;  // '('
    std::vector<NodePtr> args;
    for (std::size_t i = 0; i < arity; ++i) {
      if (i > 0) expect_symbol(",", "',' and the next argument of " + name + "()");
      args.push_back(number_operand(sum(), "an argument (a number)"));
    }
    expect_symbol(")", "')' after the " + std::to_string(arity) + " argument" + (arity > 1 ? "s" : "") + " of " +
                           name + "()");
    return node(k, std::move(args));
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  bool window_ = false;
};

// ---- evaluation --------------------------------------------------------------------------------

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

constexpr std::size_t no_sample = std::numeric_limits<std::size_t>::max();

// A formula's robustness at every sample and the sample that decides each.
struct Series {
  std::vector<double> value;
  std::vector<std::size_t> witness;
};

class Evaluator {
 public:
  Evaluator(const ClaimFormula& f, const ClaimSignals& s) : formula_(f), s_(s) {}

  Series formula(const Node& n) const {
    const std::size_t count = s_.t.size();
    Series out;
    switch (n.kind) {
      case Kind::at_most:
      case Kind::at_least: {
        out.value.resize(count);
        out.witness.resize(count);
        for (std::size_t k = 0; k < count; ++k) {
          const double a = number(*n.args[0], k), b = number(*n.args[1], k);
          out.value[k] = n.kind == Kind::at_most ? b - a : a - b;
          out.witness[k] = k;
        }
        return out;
      }
      case Kind::negation:
        out = formula(*n.args[0]);
        for (double& v : out.value) v = -v;
        return out;
      case Kind::conjunction:
      case Kind::disjunction:
      case Kind::implication: {
        Series a = formula(*n.args[0]);
        const Series b = formula(*n.args[1]);
        if (n.kind == Kind::implication)
          for (double& v : a.value) v = -v;
        const bool lowest = n.kind == Kind::conjunction;
        for (std::size_t k = 0; k < count; ++k) {
          const bool take_b = lowest ? b.value[k] < a.value[k] : b.value[k] > a.value[k];
          if (take_b) {
            a.value[k] = b.value[k];
            a.witness[k] = b.witness[k];
          }
        }
        return a;
      }
      case Kind::always:
      case Kind::eventually:
        return windowed(n, formula(*n.args[0]));
      default:
        break;
    }
    return out;  // not reached: the parser gives formulas only here
  }

  double bound(const NodePtr& n, double otherwise) const { return n ? number(*n, no_sample) : otherwise; }

 private:
  // The minimum (always) or maximum (eventually) of the operand over the samples in [t_k + a, t_k + b],
  // by one pass with a monotone deque: both ends of the window only move forward with k.
  Series windowed(const Node& n, const Series& inner) const {
    const double a = bound(n.from, 0.0), b = bound(n.to, infinity);
    if (std::isnan(a) || std::isnan(b) || a > b)
      throw ConfigError("claim '" + formula_.name() + "': the window [" + format_real(a) + ", " + format_real(b) +
                        "] of '" + printable(formula_.text()) + "' is empty or not a number; allowed: [a, b] with a <= b");
    const bool lowest = n.kind == Kind::always;
    const std::size_t count = s_.t.size();
    Series out;
    out.value.assign(count, lowest ? infinity : -infinity);
    out.witness.assign(count, no_sample);
    std::deque<std::size_t> window;
    std::size_t next = 0;
    auto better = [&](double x, double y) { return lowest ? x <= y : x >= y; };
    for (std::size_t k = 0; k < count; ++k) {
      const double slack = 1e-9 * std::max(1.0, std::abs(s_.t[k]));  // a bound computed to land on a sample
      const double from = s_.t[k] + a - slack, to = s_.t[k] + b + slack;
      while (next < count && s_.t[next] <= to) {
        while (!window.empty() && better(inner.value[next], inner.value[window.back()])) window.pop_back();
        window.push_back(next++);
      }
      while (!window.empty() && s_.t[window.front()] < from) window.pop_front();
      if (!window.empty()) {
        out.value[k] = inner.value[window.front()];
        out.witness[k] = inner.witness[window.front()];
      }
    }
    return out;
  }

  double number(const Node& n, std::size_t k) const {
    switch (n.kind) {
      case Kind::number: return n.number;
      case Kind::name: {
        if (k != no_sample)
          if (auto it = s_.signals.find(n.name); it != s_.signals.end()) return it->second[k];
        if (auto it = s_.parameters.find(n.name); it != s_.parameters.end()) return it->second;
        throw ConfigError("claim '" + formula_.name() + "': unknown " + (k == no_sample ? "parameter" : "signal") +
                          " '" + printable(n.name) + "'");
      }
      case Kind::negate: return -number(*n.args[0], k);
      case Kind::add: return number(*n.args[0], k) + number(*n.args[1], k);
      case Kind::subtract: return number(*n.args[0], k) - number(*n.args[1], k);
      case Kind::multiply: return number(*n.args[0], k) * number(*n.args[1], k);
      case Kind::divide: return number(*n.args[0], k) / number(*n.args[1], k);
      case Kind::abs: return std::abs(number(*n.args[0], k));
      case Kind::sqrt: return std::sqrt(number(*n.args[0], k));
      case Kind::min: return std::min(number(*n.args[0], k), number(*n.args[1], k));
      case Kind::max: return std::max(number(*n.args[0], k), number(*n.args[1], k));
      default: return 0.0;
    }
  }

  const ClaimFormula& formula_;
  const ClaimSignals& s_;
};

// The signals a predicate compares, for its unit.
void signals_in(const Node& n, const ClaimSignals& s, std::set<std::string>& names) {
  if (n.kind == Kind::name && s.signals.count(n.name)) names.insert(n.name);
  for (const auto& a : n.args) signals_in(*a, s, names);
}

// The unit of the formula's predicates when they agree ("" when one is unknown or they differ).
void predicate_units(const Node& n, const ClaimSignals& s, std::set<std::string>& units) {
  if (n.kind == Kind::at_most || n.kind == Kind::at_least) {
    std::set<std::string> names;
    signals_in(n, s, names);
    if (names.empty()) units.insert("");
    for (const auto& name : names) {
      const auto it = s.units.find(name);
      units.insert(it == s.units.end() ? "" : it->second);
    }
    return;
  }
  for (const auto& a : n.args) predicate_units(*a, s, units);
}

void check_lengths(const ClaimFormula& f, const ClaimSignals& s) {
  if (s.t.empty()) throw ConfigError("claim '" + f.name() + "': the run has no sample to evaluate it on");
  for (const auto& name : f.signal_names())
    if (auto it = s.signals.find(name); it != s.signals.end() && it->second.size() != s.t.size())
      throw ConfigError("claim '" + f.name() + "': the signal '" + name + "' has " + std::to_string(it->second.size()) +
                        " samples for " + std::to_string(s.t.size()) + " times");
}

std::vector<std::string> keys_of(const ClaimSignals& s, bool signals) {
  std::vector<std::string> out;
  if (signals)
    for (const auto& [name, _] : s.signals) out.push_back(name);
  for (const auto& [name, _] : s.parameters) out.push_back(name);
  return out;
}

}  // namespace

ClaimFormula parse_claim(const std::string& name, const std::string& text) {
  try {
    Parser parser(tokenize(text));
    ClaimFormula f;
    f.root_ = parser.parse();
    f.name_ = name;
    f.text_ = text;
    f.signal_names_ = std::move(parser.signal_names);
    f.window_names_ = std::move(parser.window_names);
    return f;
  } catch (const ParseError& e) {
    throw ConfigError("claim '" + printable(name) + "': at character " + std::to_string(e.position) + " of '" +
                      printable(text) + "': expected " + e.expected + ", found " + e.found);
  }
}

std::vector<std::string> nearest_names(const std::string& name, const std::vector<std::string>& known) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> out;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best) {
      best = d;
      out.clear();
    }
    if (d == best && out.size() < 3) out.push_back(k);
  }
  return out;
}

void check_claim_names(const ClaimFormula& formula, const std::vector<std::string>& signals,
                       const std::vector<std::string>& parameters) {
  auto refuse = [&](const std::string& what, const std::string& name, const std::vector<std::string>& known) {
    std::string message = "claim '" + formula.name() + "': unknown " + what + " '" + printable(name) + "' in '" +
                          printable(formula.text()) + "'";
    const std::vector<std::string> near = nearest_names(name, known);
    if (!near.empty()) {
      message += "; nearest: ";
      for (std::size_t i = 0; i < near.size(); ++i) message += (i ? ", " : "") + near[i];
    } else {
      message += "; the run has no such name";
    }
    throw ConfigError(message);
  };
  std::vector<std::string> both = signals;
  both.insert(both.end(), parameters.begin(), parameters.end());
  for (const auto& n : formula.signal_names())
    if (std::find(both.begin(), both.end(), n) == both.end()) refuse("signal", n, both);
  for (const auto& n : formula.window_names())
    if (std::find(parameters.begin(), parameters.end(), n) == parameters.end())
      refuse("parameter (a window's bound is a number or a parameter, not a signal)", n, parameters);
}

std::vector<double> claim_robustness_series(const ClaimFormula& formula, const ClaimSignals& signals) {
  check_claim_names(formula, keys_of(signals, true), keys_of(signals, false));
  check_lengths(formula, signals);
  return Evaluator(formula, signals).formula(formula.root()).value;
}

Robustness claim_robustness(const ClaimFormula& formula, const ClaimSignals& signals) {
  check_claim_names(formula, keys_of(signals, true), keys_of(signals, false));
  check_lengths(formula, signals);
  const Series series = Evaluator(formula, signals).formula(formula.root());
  Robustness r;
  r.value = series.value.front();
  if (series.witness.front() != no_sample) r.time = signals.t[series.witness.front()];
  std::set<std::string> units;
  predicate_units(formula.root(), signals, units);
  if (units.size() == 1) r.unit = *units.begin();
  return r;
}

}  // namespace usv
