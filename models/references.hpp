#pragma once
// Reference trajectories with analytic derivatives and a continuous heading.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/core/reference.hpp"

USVTRACK_API_BEGIN
namespace usv {

// eq. (55) generalised: a planar epicycle
//   x_d = s (A1 sin(w1 t) + A2 sin(w2 t)),  y_d = s (-A1 cos(w1 t) + A2 cos(w2 t)),
//   psi_d = heading of (x_d', y_d'),
// with the paper's s = 0.2, A1 = 20, A2 = 1.2, w1 = 6/50, w2 = 30/50. Its velocity is
// s A1 w1 e^{i w1 t} (1 + q e^{-i (w1 + w2) t}) with q = A2 w2 / (A1 w1) < 1, so the heading
// w1 t + atan2(-q sin(W t), 1 + q cos(W t)) is continuous in closed form (no unwrapping).
// The keys of reference.type = epicycle, in [reference] beside those of the other types.
struct EpicycleParameters {
  double scale = 0.2, a1 = 20.0, a2 = 1.2, w1 = 6.0 / 50.0, w2 = 30.0 / 50.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("scale", scale, "0.2", "epicycle: overall scale (0.2 in eq. 55)", "m").above(0);
    a.real("a1", a1, "20", "epicycle: main amplitude (20 in eq. 55)").above(0);
    a.real("a2", a2, "1.2", "epicycle: second amplitude (1.2 in eq. 55)").at_least(0);
    a.real("w1", w1, "6/50", "epicycle: main rate (6/50 in eq. 55)", "rad/s").above(0);
    // A2 = 0 leaves the main circle alone: its rate w2 then acts on nothing.
    a.real("w2", w2, "30/50", "epicycle: second rate (30/50 in eq. 55)", "rad/s")
        .at_least(0)
        .used_when({{unless("a2", {"0"})}});
  }
};

class EpicycleReference final : public Reference {
 public:
  // Throws std::invalid_argument unless scale, A1, w1 > 0, A2, w2 >= 0 and A2 w2 < A1 w1.
  explicit EpicycleReference(const EpicycleParameters& p = {});
  ReferenceSample at(double t) const override;

 private:
  double s_, a1_, a2_, w1_, w2_, q_;
};

// A circle of the given radius about a centre, travelled at angular rate omega (sign = direction).
struct CircleParameters {
  double center_x = 0.0, center_y = 0.0, radius = 5.0, omega = 0.1, phase = 0.0;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("center_x", center_x, "0", "circle: centre x", "m");
    a.real("center_y", center_y, "0", "circle: centre y", "m");
    a.real("radius", radius, "5", "circle: radius", "m").above(0);
    a.real("omega", omega, "0.1", "circle: angular rate, sign = direction", "rad/s");
    a.real("phase", phase, "0", "circle: initial angle", "rad");
  }
};

class CircleReference final : public Reference {
 public:
  explicit CircleReference(const CircleParameters& p);  // throws std::invalid_argument for omega = 0
  ReferenceSample at(double t) const override;

 private:
  double cx_, cy_, radius_, omega_, phase_;
};

// A straight line from a start point along a fixed heading at constant speed.
struct LineParameters {
  double x0 = 0.0, y0 = 0.0, heading = 0.0, speed = 0.5;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("x0", x0, "0", "line: start x", "m");
    a.real("y0", y0, "0", "line: start y", "m");
    a.real("heading", heading, "0", "line: heading", "rad");
    a.real("speed", speed, "0.5", "line: speed", "m/s");
  }
};

class StraightLineReference final : public Reference {
 public:
  explicit StraightLineReference(const LineParameters& p);
  ReferenceSample at(double t) const override;

 private:
  double x0_, y0_, heading_, speed_;
};

}  // namespace usv
USVTRACK_API_END
