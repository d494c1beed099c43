#include "usvtrack/models/references.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "usvtrack/core/reference_registry.hpp"

namespace usv {

EpicycleReference::EpicycleReference(const EpicycleParameters& p)
    : s_(p.scale), a1_(p.a1), a2_(p.a2), w1_(p.w1), w2_(p.w2), q_(p.a2 * p.w2 / (p.a1 * p.w1)) {
  if (!(s_ > 0.0 && a1_ > 0.0 && w1_ > 0.0 && a2_ >= 0.0 && w2_ >= 0.0))
    throw std::invalid_argument("epicycle reference needs scale, A1, w1 > 0 and A2, w2 >= 0");
  if (!(q_ < 1.0))
    throw std::invalid_argument("epicycle reference needs A2 w2 < A1 w1 so that its speed never vanishes");
}

ReferenceSample EpicycleReference::at(double t) const {
  const double c1 = std::cos(w1_ * t), s1 = std::sin(w1_ * t);
  const double c2 = std::cos(w2_ * t), s2 = std::sin(w2_ * t);
  ReferenceSample r;
  // eq. (55) and its time derivatives up to the third (for the heading's second derivative)
  const double x = s_ * (a1_ * s1 + a2_ * s2);
  const double y = s_ * (-a1_ * c1 + a2_ * c2);
  const double xd = s_ * (a1_ * w1_ * c1 + a2_ * w2_ * c2);
  const double yd = s_ * (a1_ * w1_ * s1 - a2_ * w2_ * s2);
  const double xdd = -s_ * (a1_ * w1_ * w1_ * s1 + a2_ * w2_ * w2_ * s2);
  const double ydd = s_ * (a1_ * w1_ * w1_ * c1 - a2_ * w2_ * w2_ * c2);
  const double xddd = -s_ * (a1_ * w1_ * w1_ * w1_ * c1 + a2_ * w2_ * w2_ * w2_ * c2);
  const double yddd = -s_ * (a1_ * w1_ * w1_ * w1_ * s1 - a2_ * w2_ * w2_ * w2_ * s2);

  const double big_w = w1_ + w2_;
  const double psi = w1_ * t + std::atan2(-q_ * std::sin(big_w * t), 1.0 + q_ * std::cos(big_w * t));
  const double speed2 = xd * xd + yd * yd;
  const double n = xd * ydd - yd * xdd;             // psi_dot = n / speed2
  const double n_dot = xd * yddd - yd * xddd;
  const double speed2_dot = 2.0 * (xd * xdd + yd * ydd);
  r.position = {x, y, psi};
  r.velocity = {xd, yd, n / speed2};
  r.acceleration = {xdd, ydd, (n_dot * speed2 - n * speed2_dot) / (speed2 * speed2)};
  return r;
}

CircleReference::CircleReference(const CircleParameters& p)
    : cx_(p.center_x), cy_(p.center_y), radius_(p.radius), omega_(p.omega), phase_(p.phase) {
  if (!(radius_ > 0.0) || omega_ == 0.0) throw std::invalid_argument("circle reference needs radius > 0, omega != 0");
}

ReferenceSample CircleReference::at(double t) const {
  const double th = omega_ * t + phase_;
  const double c = std::cos(th), s = std::sin(th);
  ReferenceSample r;
  r.position = {cx_ + radius_ * c, cy_ + radius_ * s, th + (omega_ > 0.0 ? pi / 2.0 : -pi / 2.0)};
  r.velocity = {-radius_ * omega_ * s, radius_ * omega_ * c, omega_};
  r.acceleration = {-radius_ * omega_ * omega_ * c, -radius_ * omega_ * omega_ * s, 0.0};
  return r;
}

StraightLineReference::StraightLineReference(const LineParameters& p)
    : x0_(p.x0), y0_(p.y0), heading_(p.heading), speed_(p.speed) {}

ReferenceSample StraightLineReference::at(double t) const {
  const double c = std::cos(heading_), s = std::sin(heading_);
  ReferenceSample r;
  r.position = {x0_ + speed_ * t * c, y0_ + speed_ * t * s, heading_};
  r.velocity = {speed_ * c, speed_ * s, 0.0};
  r.acceleration = Vec3::Zero();
  return r;
}

namespace {

// reference.type = epicycle, circle, line: registered in this order, which is the order of the
// choices of reference.type.
ReferenceFactory epicycle_factory() {
  return reference_factory<EpicycleParameters>("epicycle", "the epicycle of eq. (55)",
                                                [](const EpicycleParameters& p) -> std::unique_ptr<Reference> {
                                                  return std::make_unique<EpicycleReference>(p);
                                                });
}

ReferenceFactory circle_factory() {
  return reference_factory<CircleParameters>("circle", "a circle travelled at a constant angular rate",
                                              [](const CircleParameters& p) -> std::unique_ptr<Reference> {
                                                return std::make_unique<CircleReference>(p);
                                              });
}

ReferenceFactory line_factory() {
  return reference_factory<LineParameters>("line", "a straight line at a constant speed",
                                            [](const LineParameters& p) -> std::unique_ptr<Reference> {
                                              return std::make_unique<StraightLineReference>(p);
                                            });
}

}  // namespace

USVTRACK_REGISTER_REFERENCE(epicycle_factory)
USVTRACK_REGISTER_REFERENCE(circle_factory)
USVTRACK_REGISTER_REFERENCE(line_factory)

}  // namespace usv
