#pragma once
// Reference trajectories with analytic derivatives and a continuous heading.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/reference.hpp"

USVTRACK_API_BEGIN
namespace usv {

// eq. (55) generalised: a planar epicycle
//   x_d = s (A1 sin(w1 t) + A2 sin(w2 t)),  y_d = s (-A1 cos(w1 t) + A2 cos(w2 t)),
//   psi_d = heading of (x_d', y_d'),
// with the paper's s = 0.2, A1 = 20, A2 = 1.2, w1 = 6/50, w2 = 30/50. Its velocity is
// s A1 w1 e^{i w1 t} (1 + q e^{-i (w1 + w2) t}) with q = A2 w2 / (A1 w1) < 1, so the heading
// w1 t + atan2(-q sin(W t), 1 + q cos(W t)) is continuous in closed form (no unwrapping).
class EpicycleReference final : public Reference {
 public:
  EpicycleReference(double scale = 0.2, double a1 = 20.0, double a2 = 1.2, double w1 = 6.0 / 50.0,
                    double w2 = 30.0 / 50.0);
  ReferenceSample at(double t) const override;

 private:
  double s_, a1_, a2_, w1_, w2_, q_;
};

// A circle of the given radius about a centre, travelled at angular rate omega (sign = direction).
class CircleReference final : public Reference {
 public:
  CircleReference(double cx, double cy, double radius, double omega, double phase);
  ReferenceSample at(double t) const override;

 private:
  double cx_, cy_, radius_, omega_, phase_;
};

// A straight line from a start point along a fixed heading at constant speed.
class StraightLineReference final : public Reference {
 public:
  StraightLineReference(double x0, double y0, double heading, double speed);
  ReferenceSample at(double t) const override;

 private:
  double x0_, y0_, heading_, speed_;
};

}  // namespace usv
USVTRACK_API_END
