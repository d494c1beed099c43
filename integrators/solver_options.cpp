#include "usvtrack/integrators/solver_options.hpp"

#include "usvtrack/core/errors.hpp"

namespace usv {

const char* method_name(IntegrationMethod m) {
  switch (m) {
    case IntegrationMethod::bdf: return "bdf";
    case IntegrationMethod::adams: return "adams";
    case IntegrationMethod::rk4: return "rk4";
    case IntegrationMethod::erk: return "erk";
  }
  return "unknown";
}

const char* explicit_pair_name(ExplicitPair p) {
  switch (p) {
    case ExplicitPair::bogacki_shampine_3: return "bogacki_shampine_3";
    case ExplicitPair::dormand_prince_5: return "dormand_prince_5";
    case ExplicitPair::fehlberg_8: return "fehlberg_8";
  }
  return "unknown";
}

namespace {
constexpr IntegrationMethod every_method[] = {IntegrationMethod::bdf, IntegrationMethod::adams, IntegrationMethod::rk4,
                                              IntegrationMethod::erk};
constexpr ExplicitPair every_pair[] = {ExplicitPair::bogacki_shampine_3, ExplicitPair::dormand_prince_5,
                                       ExplicitPair::fehlberg_8};
}  // namespace

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (IntegrationMethod m : every_method) names.emplace_back(method_name(m));
  return names;
}

std::vector<std::string> adaptive_method_names() {
  std::vector<std::string> names;
  for (IntegrationMethod m : every_method)
    if (m != IntegrationMethod::rk4) names.emplace_back(method_name(m));
  return names;
}

const Choices<IntegrationMethod>& method_choices() {
  static const Choices<IntegrationMethod> choices = [] {
    Choices<IntegrationMethod> c;
    for (IntegrationMethod m : every_method) c.emplace_back(method_name(m), m);
    return c;
  }();
  return choices;
}

std::vector<std::string> explicit_pair_names() {
  std::vector<std::string> names;
  for (ExplicitPair p : every_pair)
    names.emplace_back(explicit_pair_name(p));
  return names;
}

std::optional<ExplicitPair> explicit_pair_from_name(const std::string& name) {
  for (ExplicitPair p : every_pair)
    if (name == explicit_pair_name(p)) return p;
  return std::nullopt;
}

const Choices<ExplicitPair>& explicit_pair_choices() {
  static const Choices<ExplicitPair> choices = [] {
    Choices<ExplicitPair> c;
    for (ExplicitPair p : every_pair) c.emplace_back(explicit_pair_name(p), p);
    return c;
  }();
  return choices;
}

const char* nonlinear_solver_name(NonlinearSolver s) { return s == NonlinearSolver::newton ? "newton" : "fixed_point"; }

void SolverOptions::check(const std::string& prefix) const {
  // CVODE allocates BDF for order 5 at most and Adams for 12: a larger maximum fails every run.
  if (method == IntegrationMethod::bdf && max_order > 5)
    throw ConfigError("key '" + prefix + "max_order' = " + std::to_string(max_order) +
                      " is above the largest order of bdf, 5; allowed: 0 (the method's own) to 5 with " + prefix +
                      "method = bdf, to 12 with adams");
}

}  // namespace usv
