#include "usvtrack/models/cybership2.hpp"

#include <cmath>
#include <memory>

#include "usvtrack/core/types.hpp"
#include "usvtrack/core/vessel_registry.hpp"

namespace usv {

CybershipII::CybershipII(CybershipParameters p, ParameterVariation variation) : p_(p), variation_(variation) {
  // eq. (3)
  m11_ = p_.m - p_.X_udot;
  m22_ = p_.m - p_.Y_vdot;
  m23_ = p_.m * p_.x_g - p_.Y_rdot;
  m32_ = p_.m * p_.x_g - p_.N_vdot;
  m33_ = p_.I_z - p_.N_rdot;
}

Mat3 CybershipII::nominal_inertia() const {
  Mat3 m;
  m << m11_, 0.0, 0.0, 0.0, m22_, m23_, 0.0, m32_, m33_;
  return m;
}

// Factors 1 + Delta/p' of eq. (56); all 1 without variation.
CybershipII::Variation CybershipII::variation_at(double t) const {
  Variation f;
  if (variation_.enabled) {
    const double k = variation_.scale;
    // sin(w t + phi) = sin(w t) cos(phi) + cos(w t) sin(phi): one sin/cos pair for the eight
    // terms (0.2 t by the double angle), which matters because this runs in every RHS.
    const double s1 = std::sin(0.1 * t), c1 = std::cos(0.1 * t);
    const double s2 = 2.0 * s1 * c1, c2 = (c1 - s1) * (c1 + s1);
    constexpr double half_sqrt2 = 0.70710678118654752440, half_sqrt3 = 0.86602540378443864676;
    const double s1_pi3 = 0.5 * s1 + half_sqrt3 * c1;  // sin(0.1 t + pi/3)
    f.m11 = 1.0 + k * s1;                                      // eq. (56)
    f.m22 = 1.0 + k * half_sqrt2 * (s2 + c2);                  // sin(0.2 t + pi/4)
    f.m23 = 1.0 + k * s1_pi3;                                  // sin(0.1 t + pi/3)
    f.m33 = 1.0 + k * (half_sqrt3 * s1 + 0.5 * c1);            // sin(0.1 t + pi/6)
    f.d11 = 1.0 + k * s1_pi3;                                  // sin(0.1 t + pi/3)
    f.d22 = 1.0 + k * c2;                                      // sin(0.2 t + pi/2)
    f.d23 = 1.0 + k * s2;                                      // sin(0.2 t)
    f.d32 = 1.0 + k * (half_sqrt3 * s2 + 0.5 * c2);            // sin(0.2 t + pi/6)
  }
  return f;
}

Mat3 CybershipII::damping(const Variation& f, const Vec3& nu) const {
  // eq. (5)
  const double au = std::abs(nu[0]), av = std::abs(nu[1]), ar = std::abs(nu[2]);
  const double d11 = -p_.X_u - (p_.X_absu_u * au + p_.X_uuu * nu[0] * nu[0]);
  const double d22 = -p_.Y_v - (p_.Y_absv_v * av + p_.Y_absr_v * ar);
  const double d23 = -p_.Y_r - (p_.Y_absv_r * av + p_.Y_absr_r * ar);
  const double d32 = -p_.N_v - (p_.N_absv_v * av + p_.N_absr_v * ar);
  const double d33 = -p_.N_r - (p_.N_absv_r * av + p_.N_absr_r * ar);
  Mat3 d;
  d << f.d11 * d11, 0.0, 0.0, 0.0, f.d22 * d22, f.d23 * d23, 0.0, f.d32 * d32, d33;
  return d;
}

void CybershipII::evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const {
  const double u = nu[0], v = nu[1], r = nu[2];
  const Variation f = variation_at(t);
  const double m11 = f.m11 * m11_, m22 = f.m22 * m22_, m23 = f.m23 * m23_, m32 = m32_, m33 = f.m33 * m33_;
  out.inertia << m11, 0.0, 0.0, 0.0, m22, m23, 0.0, m32, m33;  // eq. (3)

  // eq. (4); the Coriolis terms follow the actual masses (Delta c from Delta m).
  const double c13 = -m22 * v - m23 * r;
  const double c23 = m11 * u;
  out.coriolis << 0.0, 0.0, c13, 0.0, 0.0, c23, -c13, -c23, 0.0;
  out.damping = damping(f, nu);
}

bool CybershipII::relative_velocity_terms(double t, const Vec3& nu, const Vec3& nu_r,
                                          RelativeVelocityTerms& out) const {
  // eq. (3) split into M_RB (m, m x_g, I_z) and M_A (-X_udot, ...), each varied by eq. (56)'s factor
  // of the entry they make up together, so that M_RB + M_A is eq. (3)'s M and, at nu_r = nu, the
  // forces below add up to eq. (4)'s C(nu) nu and eq. (5)'s D(nu) nu.
  const Variation f = variation_at(t);
  const double rb11 = f.m11 * p_.m, rb22 = f.m22 * p_.m, rb23 = f.m23 * p_.m * p_.x_g, rb32 = p_.m * p_.x_g,
               rb33 = f.m33 * p_.I_z;
  const double a11 = f.m11 * -p_.X_udot, a22 = f.m22 * -p_.Y_vdot, a23 = f.m23 * -p_.Y_rdot, a32 = -p_.N_vdot,
               a33 = f.m33 * -p_.N_rdot;
  out.rigid_body_inertia << rb11, 0.0, 0.0, 0.0, rb22, rb23, 0.0, rb32, rb33;
  out.added_mass << a11, 0.0, 0.0, 0.0, a22, a23, 0.0, a32, a33;
  // C(nu) nu of eq. (4)'s form: [c13 r, c23 r, -c13 u - c23 v] with c13 = -m22 v - m23 r, c23 = m11 u.
  const auto coriolis_force = [](double m11, double m22, double m23, const Vec3& n) {
    const double c13 = -m22 * n[1] - m23 * n[2], c23 = m11 * n[0];
    return Vec3{c13 * n[2], c23 * n[2], -c13 * n[0] - c23 * n[1]};
  };
  out.rigid_body_force = coriolis_force(rb11, rb22, rb23, nu);
  out.hydrodynamic_force = coriolis_force(a11, a22, a23, nu_r) + damping(f, nu_r) * nu_r;
  return true;
}

namespace {

// vessel.model = cybership2: the plant with the variations of eq. (56) when vessel.uncertainty =
// eq56, the nominal model (what the controllers know) without them.
VesselFactory cybership2_factory() {
  return vessel_factory<CybershipVesselParameters>(
      "cybership2", "Cybership II, eqs. (1)-(5), with the parameter variations of eq. (56)",
      [](const CybershipVesselParameters& p) {
        VesselModels models;
        models.plant = std::make_unique<CybershipII>(CybershipParameters{}, p.variation());
        models.nominal = std::make_unique<CybershipII>(CybershipParameters{});
        return models;
      });
}

}  // namespace

USVTRACK_REGISTER_VESSEL(cybership2_factory)

}  // namespace usv
