#include "usvtrack/controllers/predefined_time_manifold.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/notation.hpp"

namespace usv {

namespace {

// g(tau) = tau^delta e^{-kappa/tau} with tau = T - t, so Gamma = g chi, Gamma_dot = -g' chi,
// Gamma_ddot = g'' chi.
struct GammaProfile {
  double g, dg, ddg;
};

GammaProfile profile(const ManifoldParameters& p, double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  const double g = std::pow(tau, p.delta) * std::exp(-p.kappa / tau);
  const double k1 = p.delta / tau + p.kappa / (tau * tau);
  const double k2 = -p.delta / (tau * tau) - 2.0 * p.kappa / (tau * tau * tau);
  return {g, g * k1, g * (k1 * k1 + k2)};
}

const char* dof_name(int i) { return i == 0 ? "x" : i == 1 ? "y" : "psi"; }

}  // namespace

void ManifoldParameters::check(const std::string& prefix) const {
  if (settling_time < predefined_time)
    throw ConfigError("key '" + prefix + "settling_time' = " + format_real(settling_time) +
                      " is below predefined_time = " + format_real(predefined_time) +
                      "; allowed: settling_time >= predefined_time (Theorem 2: T_c = max(T_0, T))");
}

double PredefinedTimeManifold::settling_time(const ManifoldParameters& p, double a, double X0) {
  const double gamma = p.gamma();
  return p.alpha * (std::exp(p.b / p.alpha * std::pow(std::abs(X0), gamma)) - 1.0) /
         (p.b * gamma * std::pow(a, 1.0 / p.alpha));
}

std::array<double, 2> eq41_residual(const ManifoldParameters& p, double e0, double w0, double chi) {
  const GammaProfile g = profile(p, p.predefined_time);
  const double X0 = e0 - g.g * chi;      // X(0) = eta_e(0) - Gamma(0)
  const double Xdot0 = w0 + g.dg * chi;  // X_dot(0) = omega_e(0) - Gamma_dot(0)
  const double gamma = p.gamma();
  const double absX = std::pow(std::abs(X0), gamma);
  // first equation of (41) solved for a
  const double a = std::pow(p.alpha * std::expm1(p.b / p.alpha * absX) / (p.b * gamma * p.settling_time), p.alpha);
  return {a * std::exp(-p.b * absX) * X0 + sig(Xdot0, p.alpha), a};  // second equation of (41)
}

PredefinedTimeManifold::PredefinedTimeManifold(const ManifoldParameters& params, const Vec3& e0, const Vec3& w0)
    : p_(params) {
  // Each DOF is a scalar root-finding problem in chi_i. The residual is continuous, so every
  // sign change on a fine logarithmic grid over |chi| in [1e-9, 1e6] brackets a root; bisection
  // refines it. Of several roots the one with the smallest |chi| (the least Gamma) is taken.
  std::vector<double> grid;
  const int per_side = 3000;
  for (int k = per_side; k >= 0; --k) grid.push_back(-std::pow(10.0, -9.0 + 15.0 * k / per_side));
  grid.push_back(0.0);
  for (int k = 0; k <= per_side; ++k) grid.push_back(std::pow(10.0, -9.0 + 15.0 * k / per_side));

  for (int i = 0; i < 3; ++i) {
    if (e0[i] == 0.0 && w0[i] == 0.0) {  // on the reference already: X stays 0 for any a
      solution_.a[i] = 1.0;
      solution_.chi[i] = 0.0;
      continue;
    }
    double best_chi = std::numeric_limits<double>::quiet_NaN(), best_a = 0.0;
    auto f = [&](double chi) { return eq41_residual(p_, e0[i], w0[i], chi); };
    double prev_chi = grid.front(), prev_f = f(prev_chi)[0];
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const double chi = grid[k], fc = f(chi)[0];
      if (std::isfinite(prev_f) && std::isfinite(fc) && (prev_f == 0.0 || prev_f * fc < 0.0)) {
        double lo = prev_chi, hi = chi, flo = prev_f;
        for (int it = 0; it < 200 && flo != 0.0; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (mid == lo || mid == hi) break;
          const double fm = f(mid)[0];
          if ((fm < 0.0) == (flo < 0.0)) {
            lo = mid;
            flo = fm;
          } else {
            hi = mid;
          }
        }
        const double root = flo == 0.0 ? lo : 0.5 * (lo + hi);
        const double a = f(root)[1];
        if (a > 0.0 && std::isfinite(a)) {
          ++solution_.roots_found[i];
          if (!(std::abs(root) >= std::abs(best_chi))) {
            best_chi = root;
            best_a = a;
          }
        }
      }
      prev_chi = chi;
      prev_f = fc;
    }
    if (!std::isfinite(best_chi)) {
      std::ostringstream msg;
      msg << "eq. (41) has no solution for DOF " << dof_name(i) << " with T = " << p_.predefined_time
          << ", T_c = " << p_.settling_time << ", alpha = " << p_.alpha << ", b = " << p_.b
          << " (eta_e(0) = " << e0[i] << ", omega_e(0) = " << w0[i]
          << "); no sign change of its residual for |chi| in [1e-9, 1e6]. Try another T_c, b or alpha.";
      throw ConfigError(msg.str());
    }
    solution_.a[i] = best_a;
    solution_.chi[i] = best_chi;
  }
  const GammaProfile g0 = profile(p_, p_.predefined_time);
  for (int i = 0; i < 3; ++i) {
    solution_.X0[i] = e0[i] - g0.g * solution_.chi[i];
    solution_.Xdot0[i] = w0[i] + g0.dg * solution_.chi[i];
    solution_.predicted_T0[i] = settling_time(p_, solution_.a[i], solution_.X0[i]);
  }
}

GammaSample PredefinedTimeManifold::gamma(double t) const {
  const GammaProfile g = profile(p_, p_.predefined_time - t);  // zero for t >= T, eq. (27)
  return {g.g * solution_.chi, -g.dg * solution_.chi, g.ddg * solution_.chi};
}

ManifoldSample PredefinedTimeManifold::evaluate(double t, const Vec3& eta_e, const Vec3& omega_e) const {
  ManifoldSample m;
  m.gamma = gamma(t);
  m.X = eta_e - m.gamma.value;
  m.Xdot = omega_e - m.gamma.rate;
  const double gamma_exp = p_.gamma();
  for (int i = 0; i < 3; ++i) {
    const double absXg = std::pow(std::abs(m.X[i]), gamma_exp);
    m.gain[i] = solution_.a[i] * std::exp(-p_.b * absXg);
    // One power per DOF: |X_dot|^alpha = |X_dot|^2 / |X_dot|^(2-alpha) and
    // |X_dot|^(alpha-1) = |X_dot| / |X_dot|^(2-alpha) (to a few ulp; this runs in every RHS).
    const double abs_rate = std::abs(m.Xdot[i]);
    const double pow_2_minus_alpha = std::pow(abs_rate, 2.0 - p_.alpha);
    const double pow_alpha = pow_2_minus_alpha > 0.0 ? abs_rate * abs_rate / pow_2_minus_alpha : 0.0;
    m.Xdot_pow_alpha_minus_1[i] = pow_2_minus_alpha > 0.0 ? abs_rate / pow_2_minus_alpha : 0.0;
    const double direction = sign(m.Xdot[i]);
    m.s[i] = m.gain[i] * m.X[i] + direction * pow_alpha;  // eq. (25)
    // s_dot = 0 solved for X_ddot (eq. 31's bracket, with PAPER-NOTES note 1's factor)
    m.Xddot_equivalent[i] =
        -(m.gain[i] / p_.alpha) * (1.0 - p_.b * gamma_exp * absXg) * direction * pow_2_minus_alpha;
  }
  return m;
}

Vec3 PredefinedTimeManifold::s_dot(const ManifoldSample& m, const Vec3& Xddot) const {
  Vec3 out;
  const double gamma_exp = p_.gamma();
  for (int i = 0; i < 3; ++i) {
    const double absXg = std::pow(std::abs(m.X[i]), gamma_exp);
    out[i] = m.gain[i] * m.Xdot[i] * (1.0 - p_.b * gamma_exp * absXg) +
             p_.alpha * std::pow(std::abs(m.Xdot[i]), p_.alpha - 1.0) * Xddot[i];  // eq. (29), corrected
  }
  return out;
}

}  // namespace usv
