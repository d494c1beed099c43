#pragma once
// The [wind] section: a mean wind with gusts and the loads it puts on the vessel's hull and
// superstructure (Fossen 2021, section 10.1), added to whatever disturbance.type gives.
//
//   tau_wind = 1/2 rho_a V_rw^2 [C_X(gamma_rw) A_F, C_Y(gamma_rw) A_L, C_N(gamma_rw) A_L L_oa]
//   u_rw = u - V_w cos(beta_w - psi),  v_rw = v - V_w sin(beta_w - psi),
//   V_rw = sqrt(u_rw^2 + v_rw^2),  gamma_rw = -atan2(v_rw, u_rw)   (0: wind on the bow)
//
// with Blendermann's (1994) coefficients, for 0 <= gamma <= pi (mirrored for gamma < 0):
//   C_X = -CD_l,AF cos(gamma) / den,  C_Y = CD_t sin(gamma) / den,
//   C_N = (s_L / L_oa - 0.18 (gamma - pi/2)) C_Y,
//   den = 1 - delta/2 (1 - CD_l / CD_t) sin^2(2 gamma),  CD_l = CD_l,AF A_F / A_L,
// CD_l,AF the bow's value for gamma <= pi/2 and the stern's beyond. The defaults are Blendermann's
// offshore supply vessel (CD_t 0.90, CD_l,AF 0.55 / 0.80, delta 0.55) and Cybership II's projected
// areas at its 1:70 scale (docs/ENVIRONMENT.md says where they come from).
//
// The gusts: V_w(t) = wind.speed + u_g(t) along the mean direction, u_g a sum of harmonics of the
// NORSOK N-003 (Frøya) spectrum of the 1-hour mean wind at 10 m (full scale),
//   S(f) = 320 (U/10)^2 (z/10)^0.45 / (1 + f~^n)^(5/(3n)),  f~ = 172 f (z/10)^(2/3) (U/10)^(-3/4),  n = 0.468,
// Froude-scaled to the vessel's scale 1:lambda (speeds and times / sqrt(lambda)):
//   U = sqrt(lambda) wind.speed,  S_model(f) = S(f / sqrt(lambda)) / lambda^(3/2).
// Component i has a frequency drawn uniformly in the i-th of wind.gust_components bands equally
// spaced in log f between wind.gust_frequency_min and _max, the amplitude sqrt(2 S(f_i) df_i) of its
// band's width and a uniform phase (std::mt19937_64 seeded with wind.gust_seed, uniform =
// (x >> 11) 2^-53): its variance is sum S(f_i) df_i, the spectrum's integral over the band.
#include <cstdint>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/parameter_struct.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class GustSpectrum { none, norsok };

// Blendermann's (1994) load coefficients of one vessel type and the vessel's windage.
struct WindageParameters {
  double frontal_area = 0.0449;   // A_F, m^2
  double lateral_area = 0.0980;   // A_L, m^2
  double length = 1.255;          // L_oa, m
  double centroid = 0.214;        // s_L: the lateral area's centroid ahead of midships, m
  double transverse_drag = 0.90;  // CD_t
  double longitudinal_drag_bow = 0.55;    // CD_l,AF(0)
  double longitudinal_drag_stern = 0.80;  // CD_l,AF(pi)
  double cross_force = 0.55;      // delta
};

struct WindParameters {
  double speed = 0.0;      // mean wind speed at the vessel's scale, m/s
  double direction = 0.0;  // degrees: the direction the wind blows TOWARDS
  double air_density = 1.225;
  GustSpectrum gust = GustSpectrum::norsok;
  int gust_components = 200;
  double gust_frequency_min = 0.005;
  double gust_frequency_max = 2.0;
  std::uint64_t gust_seed = 1;
  double scale = 70.0;  // lambda of the vessel's model scale 1:lambda (1: full scale)
  WindageParameters windage;

  template <class Archive>
  void serialize(Archive& a) {
    const std::vector<UseClause> blowing{{unless("speed", {"0"})}};
    const std::vector<UseClause> gusting{{unless("speed", {"0"}), when("gust", {"norsok"})}};
    a.real("speed", speed, "0",
           "mean wind speed at the vessel's scale (0: no wind); its loads add to disturbance.type's (Fossen 2021, "
           "section 10.1)",
           "m/s")
        .at_least(0);
    a.real("direction", direction, "0",
           "direction the wind blows TOWARDS, in DEGREES, earth frame (0: north, x; 90: east, y)", "deg")
        .at_least(0)
        .below(360)
        .used_when(blowing);
    a.real("air_density", air_density, "1.225", "rho_a", "kg/m^3").above(0).used_when(blowing);
    a.choice("gust", gust, "norsok", {{"none", GustSpectrum::none}, {"norsok", GustSpectrum::norsok}},
             "gusts along the mean direction: none, or harmonics of the NORSOK N-003 spectrum (Froude-scaled by "
             "wind.scale)")
        .used_when(blowing);
    a.integer("gust_components", gust_components, "200", "number of harmonics of the gust")
        .at_least(1)
        .at_most(100000)
        .used_when(gusting);
    a.real("gust_frequency_min", gust_frequency_min, "0.005", "lowest gust frequency, at the vessel's scale", "Hz")
        .above(0)
        .used_when(gusting);
    a.real("gust_frequency_max", gust_frequency_max, "2", "highest gust frequency, at the vessel's scale", "Hz")
        .above(0)
        .used_when(gusting);
    a.integer("gust_seed", gust_seed, "1", "seed of the gust's frequencies and phases (std::mt19937_64)")
        .at_least(0)
        .at_most(9007199254740992.0)
        .used_when(gusting);
    a.real("scale", scale, "70",
           "lambda of the vessel's scale 1:lambda, by which the full-scale gust spectrum is Froude-scaled (Cybership "
           "II: 70; 1: full scale)")
        .at_least(1)
        .used_when(gusting);
    a.real("frontal_area", windage.frontal_area, "0.0449", "projected frontal area A_F above the water", "m^2")
        .above(0)
        .used_when(blowing);
    a.real("lateral_area", windage.lateral_area, "0.0980", "projected lateral area A_L above the water", "m^2")
        .above(0)
        .used_when(blowing);
    a.real("length", windage.length, "1.255", "length overall L_oa", "m").above(0).used_when(blowing);
    a.real("centroid", windage.centroid, "0.214", "s_L: the lateral area's centroid ahead of midships", "m")
        .used_when(blowing);
    a.real("transverse_drag", windage.transverse_drag, "0.90",
           "Blendermann's CD_t (default: his offshore supply vessel)")
        .above(0)
        .used_when(blowing);
    a.real("longitudinal_drag_bow", windage.longitudinal_drag_bow, "0.55", "Blendermann's CD_l,AF for head winds")
        .above(0)
        .used_when(blowing);
    a.real("longitudinal_drag_stern", windage.longitudinal_drag_stern, "0.80", "Blendermann's CD_l,AF for stern winds")
        .above(0)
        .used_when(blowing);
    a.real("cross_force", windage.cross_force, "0.55", "Blendermann's cross-force parameter delta")
        .at_least(0)
        .at_most(1)
        .used_when(blowing);
  }
  // gust_frequency_min < gust_frequency_max (ConfigError naming both).
  void check(const std::string& prefix) const;
};

// Blendermann's C_X, C_Y, C_N at the relative wind angle gamma (rad, any sign).
Vec3 blendermann_coefficients(const WindageParameters& w, double gamma);

// The NORSOK N-003 spectrum of the along-wind gust at 10 m, full scale: U the 1-hour mean (m/s), f in Hz,
// S in (m/s)^2/Hz.
double norsok_spectrum(double mean_speed, double frequency);

struct GustComponent {
  double frequency, amplitude, phase;  // Hz, m/s, rad
};

// The gust's harmonics for the parameters (empty without gusts or wind).
std::vector<GustComponent> gust_components(const WindParameters& p);

class WindDisturbance final : public Disturbance {
 public:
  explicit WindDisturbance(const WindParameters& p);
  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override;
  // wind_x, wind_y, wind_n: tau_wind; wind_speed: V_w(t); wind_angle: gamma_rw (rad)
  std::vector<std::string> signal_names() const override;
  void signals(double t, const Vec3& eta, const Vec3& nu, double* out) const override;
  Diagnostics diagnostics() const override;

  double speed_at(double t) const;  // V_w(t) = wind.speed + u_g(t)
  const std::vector<GustComponent>& gusts() const { return gusts_; }

 private:
  struct Relative {
    double speed_squared, angle;
  };
  Relative relative(double t, const Vec3& eta, const Vec3& nu) const;
  WindParameters p_;
  double direction_rad_;
  std::vector<GustComponent> gusts_;
};

}  // namespace usv
USVTRACK_API_END
