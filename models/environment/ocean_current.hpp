#pragma once
// The [ocean_current] section: a current that is constant, or varies slowly as a first-order
// Gauss-Markov process in speed and in direction (Fossen 2021, section 10.3):
//   x_dot = -x / T + w,  w white with intensity q  (stationary variance q T / 2),
// for the deviation of the speed from ocean_current.speed and of the direction from ocean_current.direction.
//
// How it is integrated, so that a run is reproducible and the right-hand side a smooth function of
// time for CVODE: the process is drawn at knots t_k = k ocean_current.interval by its exact discretisation
//   x_{k+1} = e^{-h/T} x_k + sqrt(q T / 2 (1 - e^{-2h/T})) n_k,  n_k ~ N(0, 1)
// (std::mt19937_64 seeded with ocean_current.noise_seed, uniform = (x >> 11) 2^-53, Box-Muller; speed and
// direction drawn in turn), a knot that would leave the bounds held at the bound (Fossen's
// saturating integrator), and between knots a monotone cubic Hermite interpolant (Fritsch-Butland
// slopes) gives x(t) and x_dot(t): continuous with its derivative, inside the bounds, the knots'
// values exactly. The knots are drawn on demand, always in order, so the sequence depends on the seed
// alone and not on where the solver asks.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/ocean_current.hpp"
#include "usvtrack/core/parameter_struct.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class CurrentModel { none, constant, gauss_markov };

struct CurrentParameters {
  CurrentModel model = CurrentModel::none;
  double speed = 0.0;        // V_c (the mean of a varying current), m/s
  double direction = 0.0;    // beta_c, degrees: the direction the water flows towards, from north (x) to east (y)
  double speed_time_constant = 20.0;
  double speed_noise = 1e-5;  // (m/s)^2 / s
  double speed_min = 0.0;
  double speed_max = 0.3;
  double direction_time_constant = 20.0;
  double direction_noise = 1.0;  // deg^2 / s
  double direction_range = 30.0;  // largest |beta_c - direction|, degrees
  double interval = 1.0;
  std::uint64_t seed = 1;

  template <class Archive>
  void serialize(Archive& a) {
    const std::vector<std::string> on{"constant", "gauss-markov"}, varying{"gauss-markov"};
    a.choice("model", model, "none",
             {{"none", CurrentModel::none}, {"constant", CurrentModel::constant},
              {"gauss-markov", CurrentModel::gauss_markov}},
             "ocean current in the relative velocity nu_r = nu - nu_c (Fossen 2021, section 10.3): none (still "
             "water, eq. (1) as it stands), constant, or speed and direction each a first-order Gauss-Markov process");
    a.real("speed", speed, "0", "current speed V_c (the mean of a varying one), at the vessel's scale", "m/s")
        .at_least(0)
        .used_when("model", on);
    a.real("direction", direction, "0",
           "direction beta_c the current flows TOWARDS, in DEGREES, earth frame (0: north, x; 90: east, y)", "deg")
        .at_least(0)
        .below(360)
        .used_when("model", on);
    a.real("speed_time_constant", speed_time_constant, "20", "time constant T of the speed's Gauss-Markov process", "s")
        .above(0)
        .used_when("model", varying);
    a.real("speed_noise", speed_noise, "1e-5",
           "intensity q of the white noise driving the speed (stationary standard deviation sqrt(q T / 2))",
           "(m/s)^2/s")
        .at_least(0)
        .used_when("model", varying);
    a.real("speed_min", speed_min, "0", "least speed of the varying current", "m/s").at_least(0).used_when("model", varying);
    a.real("speed_max", speed_max, "0.3", "largest speed of the varying current", "m/s")
        .at_least(0)
        .used_when("model", varying);
    a.real("direction_time_constant", direction_time_constant, "20",
           "time constant T of the direction's Gauss-Markov process", "s")
        .above(0)
        .used_when("model", varying);
    a.real("direction_noise", direction_noise, "1",
           "intensity q of the white noise driving the direction, in DEGREES^2/s", "deg^2/s")
        .at_least(0)
        .used_when("model", varying);
    a.real("direction_range", direction_range, "30", "largest |beta_c - ocean_current.direction| of the varying current",
           "deg")
        .at_least(0)
        .at_most(180)
        .used_when("model", varying);
    a.real("interval", interval, "1",
           "spacing of the process's knots (drawn exactly there, a smooth monotone interpolant between)", "s")
        .above(0)
        .used_when("model", varying);
    a.integer("noise_seed", seed, "1", "seed of the varying current's noise (std::mt19937_64)")
        .at_least(0)
        .at_most(9007199254740992.0)
        .used_when("model", varying);
  }
  // speed_min <= speed <= speed_max for a varying current, and a knot interval below both time constants.
  void check(const std::string& prefix) const;
};

// The current of the parameters, or none for model = none.
std::unique_ptr<OceanCurrent> make_current(const CurrentParameters& p);

class ConstantCurrent final : public OceanCurrent {
 public:
  ConstantCurrent(double speed, double direction_rad);
  CurrentSample at(double) const override { return sample_; }
  Diagnostics diagnostics() const override;

 private:
  CurrentSample sample_;
};

// A scalar first-order Gauss-Markov process at knots, clamped to [low, high], with its smooth
// interpolant; the knots come from the caller's draws, in order.
class GaussMarkovKnots {
 public:
  GaussMarkovKnots(double time_constant, double intensity, double interval, double low, double high);
  double stationary_sd() const { return sd_; }
  // Appends the next knot from a standard normal draw.
  void push(double normal_draw);
  std::size_t size() const { return x_.size(); }
  // x(t) and x_dot(t) of the interpolant for t in [0, (size() - 2) interval] (knots k, k+1, k+2 are used).
  void value(double t, double& x, double& x_dot) const;

 private:
  double slope(std::size_t k) const;
  double phi_, sd_, step_sd_, h_, low_, high_;
  std::vector<double> x_;
};

class GaussMarkovCurrent final : public OceanCurrent {
 public:
  explicit GaussMarkovCurrent(const CurrentParameters& p);
  CurrentSample at(double t) const override;
  Diagnostics diagnostics() const override;

 private:
  double normal() const;
  void extend_to(double t) const;

  CurrentParameters p_;
  double direction_rad_;
  // Drawn on demand (the knots depend on the seed alone): a current serves one run at a time, as
  // the closed loop's caches do.
  mutable std::mt19937_64 engine_;
  mutable GaussMarkovKnots speed_, direction_;
};

}  // namespace usv
USVTRACK_API_END
