#pragma once
// Cybership II, eqs. (1)-(5), with the parameter set of Skjetne, Fossen and Kokotovic
// (docs/PAPER-NOTES.md) and, switchable, the time-varying parameter variations of eq. (56).
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/vessel.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct CybershipParameters {
  double m = 23.8, I_z = 1.76, x_g = 0.046;
  double X_udot = -2.0, Y_vdot = -10.0, Y_rdot = 0.0, N_vdot = 0.0, N_rdot = -1.0;
  double X_u = -0.72253, X_absu_u = -1.32742, X_uuu = -5.86643;
  double Y_v = -0.88965, Y_absv_v = -36.47287, Y_absr_v = -0.805;
  double Y_r = -7.250, Y_absv_r = -0.845, Y_absr_r = -3.450;
  double N_v = 0.03130, N_absv_v = 3.95645, N_absr_v = 0.130;
  double N_r = -1.900, N_absv_r = 0.080, N_absr_r = -0.750;
};

// Relative variation of eq. (56): Delta p = scale * p' * sin(omega t + phase) on
// m11, m22, m23, m33 and d11, d22, d23, d32 (scale = 0.2 in the paper).
struct ParameterVariation {
  bool enabled = false;
  double scale = 0.2;
};

// The [vessel] keys of vessel.model = cybership2: whether the plant varies as eq. (56) has it
// (the nominal model never does), and by how much.
enum class Uncertainty { eq56, none };
struct CybershipVesselParameters {
  Uncertainty uncertainty = Uncertainty::eq56;
  double uncertainty_scale = 0.2;

  template <class Archive>
  void serialize(Archive& a) {
    a.choice("uncertainty", uncertainty, "eq56", {{"eq56", Uncertainty::eq56}, {"none", Uncertainty::none}},
             "parameter variations of the plant, eq. (56)");
    a.real("uncertainty_scale", uncertainty_scale, "0.2", "relative amplitude of eq. (56)'s variations")
        .at_least(0)
        .used_when("uncertainty", {"eq56"});
  }
  ParameterVariation variation() const { return {uncertainty == Uncertainty::eq56, uncertainty_scale}; }
};

class CybershipII final : public VesselModel {
 public:
  explicit CybershipII(CybershipParameters p = {}, ParameterVariation variation = {});

  void evaluate(double t, const Vec3& nu, RigidBodyTerms& out) const override;
  // M_RB, M_A, C_RB(nu) nu and C_A(nu_r) nu_r + D(nu_r) nu_r (core/vessel.hpp), from the same
  // parameters: the rigid body of m, x_g and I_z, the water's of the hydrodynamic derivatives.
  bool relative_velocity_terms(double t, const Vec3& nu, const Vec3& nu_r, RelativeVelocityTerms& out) const override;

  const CybershipParameters& parameters() const { return p_; }
  const ParameterVariation& variation() const { return variation_; }
  // Nominal inertia M (eq. 3) without variation.
  Mat3 nominal_inertia() const;

 private:
  struct Variation {  // the factors 1 + Delta/p' of eq. (56) at one t
    double m11 = 1.0, m22 = 1.0, m23 = 1.0, m33 = 1.0, d11 = 1.0, d22 = 1.0, d23 = 1.0, d32 = 1.0;
  };
  Variation variation_at(double t) const;
  Mat3 damping(const Variation& f, const Vec3& nu) const;  // eq. (5), varied

  CybershipParameters p_;
  ParameterVariation variation_;
  double m11_, m22_, m23_, m32_, m33_;
};

}  // namespace usv
USVTRACK_API_END
