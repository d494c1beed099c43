#include "usvtrack/controllers/anti_windup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "usvtrack/core/errors.hpp"

namespace usv {

const Choices<AntiWindupScheme>& anti_windup_scheme_choices() {
  static const Choices<AntiWindupScheme> choices{{"none", AntiWindupScheme::none},
                                                 {"conditional", AntiWindupScheme::conditional},
                                                 {"back_calculation", AntiWindupScheme::back_calculation},
                                                 {"clamp", AntiWindupScheme::clamp}};
  return choices;
}

const Choices<EstimateUnderSaturation>& estimate_policy_choices() {
  static const Choices<EstimateUnderSaturation> choices{{"continue", EstimateUnderSaturation::keep_adapting},
                                                        {"freeze", EstimateUnderSaturation::freeze}};
  return choices;
}

const char* scheme_name(AntiWindupScheme scheme) {
  for (const auto& [word, value] : anti_windup_scheme_choices())
    if (value == scheme) return word.c_str();
  return "?";
}

void AntiWindupParameters::check(const std::string& prefix) const {
  if (scheme == AntiWindupScheme::clamp && !integral_limit)
    throw ConfigError("key '" + prefix + "anti_windup' = 'clamp' needs '" + prefix +
                      "integral_limit' (three positive bounds of the integral state); allowed: set it, or another "
                      "scheme");
}

namespace {

// The bound of clamp: no limit while integral_limit is unset.
Vec3 clamp_limit(const AntiWindupParameters& p) {
  return p.integral_limit.value_or(Vec3::Constant(std::numeric_limits<double>::infinity()));
}

}  // namespace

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
  const Vec3 limit = clamp_limit(p);
  return state.cwiseMax(-limit).cwiseMin(limit);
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
    case AntiWindupScheme::clamp: {
      const Vec3 limit = clamp_limit(p);
      for (int j = 0; j < 3; ++j)
        if ((state[j] >= limit[j] && rate[j] > 0.0) || (state[j] <= -limit[j] && rate[j] < 0.0)) out[j] = 0.0;
      break;
    }
  }
  return out;
}

double estimate_rate(const AntiWindupParameters& p, double rate, double depth) {
  if (p.estimate == EstimateUnderSaturation::freeze && rate > 0.0) return (1.0 - depth) * rate;
  return rate;
}

}  // namespace usv
