#include "usvtrack/controllers/anti_windup.hpp"

#include <algorithm>
#include <cmath>

#include "usvtrack/core/errors.hpp"

namespace usv {

const char* scheme_name(AntiWindupScheme scheme) {
  switch (scheme) {
    case AntiWindupScheme::none: return "none";
    case AntiWindupScheme::conditional: return "conditional";
    case AntiWindupScheme::back_calculation: return "back_calculation";
    case AntiWindupScheme::clamp: return "clamp";
  }
  return "?";
}

std::vector<ParameterSpec> anti_windup_parameter_specs(bool integral, bool estimate) {
  // What each key acts on: conditional integration and the estimate's freeze act through the
  // depth of saturation, which needs actuators with limits; back-calculation through the deficit
  // applied - commanded, which limits or a lag make; the clamp on the integral alone. "none" is a
  // choice among schemes only where another scheme would act.
  std::vector<ParameterSpec> specs;
  if (integral) {
    auto scheme = choice_param("anti_windup", "none", {"none", "conditional", "back_calculation", "clamp"},
                               "anti-windup of the integral state: none (as written), conditional integration, "
                               "back-calculation or a clamp (controllers/anti_windup.hpp); conditional acts only "
                               "with actuator limits, back_calculation with limits or a thruster lag");
    specs.push_back(used_when(scheme, {{when("anti_windup", {"clamp"})},
                                       {property(run_property::actuator_limits)},
                                       {when("anti_windup", {"none", "back_calculation"}),
                                        property(run_property::actuator_lag)}}));
    auto gain = real_param("anti_windup_gain", "5",
                           "k_b of back-calculation: the integral is driven back at rate k_b toward the value "
                           "consistent with the delivered force (0: none)",
                           "1/s");
    specs.push_back(used_when(above(gain, 0.0, false), "anti_windup", {"back_calculation"}));
    auto limit = vec3_param("integral_limit", "", "|integral_i| <= integral_limit_i with anti_windup = clamp",
                            "m/s, m/s, rad/s");
    limit.optional = true;
    specs.push_back(used_when(above(limit, 0.0), "anti_windup", {"clamp"}));
  }
  if (estimate) {
    auto policy = choice_param("adaptation_when_saturated", "continue", {"continue", "freeze"},
                               "continue (as written), or freeze: the adaptive estimate does not grow while an axis "
                               "is saturated (acts only with actuator limits)");
    specs.push_back(used_when(policy, {{property(run_property::actuator_limits)}}));
  }
  // The depth of saturation enters conditional integration and the freeze of an estimate only.
  std::vector<UseClause> depth_users;
  if (integral) depth_users.push_back({when("anti_windup", {"conditional"})});
  if (estimate) depth_users.push_back({when("adaptation_when_saturated", {"freeze"})});
  auto threshold = real_param("saturation_threshold", "1",
                              "c: axis i counts as saturated when |tau_cmd,i| > c tau_lim,i (for anti_windup = "
                              "conditional and adaptation_when_saturated = freeze)");
  specs.push_back(used_when(above(threshold, 0.0), depth_users));
  auto band = real_param("saturation_band", "0.1",
                         "w: the depth of saturation rises from 0 at c tau_lim to 1 at (c + w) tau_lim (0: a step)");
  specs.push_back(used_when(above(band, 0.0, false), depth_users));
  return specs;
}

AntiWindupParameters read_anti_windup_parameters(const ParameterView& p, bool integral, bool estimate) {
  AntiWindupParameters a;
  a.saturation_threshold = p.real("saturation_threshold");
  a.saturation_band = p.real("saturation_band");
  if (integral) {
    const std::string& s = p.text("anti_windup");
    a.scheme = s == "conditional"        ? AntiWindupScheme::conditional
               : s == "back_calculation" ? AntiWindupScheme::back_calculation
               : s == "clamp"            ? AntiWindupScheme::clamp
                                         : AntiWindupScheme::none;
    a.gain = p.real("anti_windup_gain");
    if (p.is_set("integral_limit")) a.integral_limit = p.vec3("integral_limit");
    if (a.scheme == AntiWindupScheme::clamp && !p.is_set("integral_limit"))
      throw ConfigError("key '" + p.prefix() + "anti_windup' = 'clamp' needs '" + p.prefix() +
                        "integral_limit' (three positive bounds of the integral state); allowed: set it, or another "
                        "scheme");
  }
  if (estimate && p.text("adaptation_when_saturated") == "freeze") a.estimate = EstimateUnderSaturation::freeze;
  return a;
}

ParameterReport anti_windup_report(const AntiWindupParameters& p, bool integral, bool estimate) {
  ParameterReport r;
  if (integral) {
    r.push_back({"anti_windup", {}, scheme_name(p.scheme), "controllers/anti_windup.hpp"});
    if (p.scheme == AntiWindupScheme::back_calculation) r.push_back({"anti_windup_gain", {p.gain}, "", "k_b (1/s)"});
    if (p.scheme == AntiWindupScheme::clamp)
      r.push_back({"integral_limit", {p.integral_limit[0], p.integral_limit[1], p.integral_limit[2]}, "", ""});
  }
  if (estimate)
    r.push_back({"adaptation_when_saturated", {}, p.estimate == EstimateUnderSaturation::freeze ? "freeze" : "continue",
                 ""});
  r.push_back({"saturation_threshold", {p.saturation_threshold}, "", "|tau_cmd,i| > c tau_lim,i is saturated"});
  r.push_back({"saturation_band", {p.saturation_band}, "", "depth 1 from (c + w) tau_lim on"});
  return r;
}

Vec3 saturation_depth(const AntiWindupParameters& p, const ActuatorView& actuator, const Vec3& tau_commanded) {
  const Vec3 limits = actuator.limits();
  Vec3 depth = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(limits[i])) continue;
    const double excess = std::abs(tau_commanded[i]) / limits[i] - p.saturation_threshold;
    if (excess <= 0.0) continue;
    depth[i] = p.saturation_band > 0.0 ? std::min(1.0, excess / p.saturation_band) : 1.0;
  }
  return depth;
}

Vec3 effective_integral(const AntiWindupParameters& p, const Vec3& state) {
  if (p.scheme != AntiWindupScheme::clamp) return state;
  return state.cwiseMax(-p.integral_limit).cwiseMin(p.integral_limit);
}

Vec3 integral_rate(const AntiWindupParameters& p, const Vec3& state, const Vec3& rate, const Vec3& correction,
                   const Vec3& saturated_correction, double depth) {
  Vec3 out = rate;
  switch (p.scheme) {
    case AntiWindupScheme::none: break;
    case AntiWindupScheme::conditional: {
      const double largest = saturated_correction.cwiseAbs().maxCoeff();
      if (!(largest > 0.0)) break;
      for (int j = 0; j < 3; ++j)
        if (rate[j] * saturated_correction[j] < 0.0)
          out[j] = (1.0 - depth * std::abs(saturated_correction[j]) / largest) * rate[j];
      break;
    }
    case AntiWindupScheme::back_calculation: out = rate + p.gain * correction; break;
    case AntiWindupScheme::clamp:
      for (int j = 0; j < 3; ++j)
        if ((state[j] >= p.integral_limit[j] && rate[j] > 0.0) || (state[j] <= -p.integral_limit[j] && rate[j] < 0.0))
          out[j] = 0.0;
      break;
  }
  return out;
}

double estimate_rate(const AntiWindupParameters& p, double rate, double depth) {
  if (p.estimate == EstimateUnderSaturation::freeze && rate > 0.0) return (1.0 - depth) * rate;
  return rate;
}

}  // namespace usv
