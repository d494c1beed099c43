#include "usvtrack/models/references.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "usvtrack/core/reference_registry.hpp"

namespace usv {

EpicycleReference::EpicycleReference(double scale, double a1, double a2, double w1, double w2)
    : s_(scale), a1_(a1), a2_(a2), w1_(w1), w2_(w2), q_(a2 * w2 / (a1 * w1)) {
  if (!(scale > 0.0 && a1 > 0.0 && w1 > 0.0 && a2 >= 0.0 && w2 >= 0.0))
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

CircleReference::CircleReference(double cx, double cy, double radius, double omega, double phase)
    : cx_(cx), cy_(cy), radius_(radius), omega_(omega), phase_(phase) {
  if (!(radius > 0.0) || omega == 0.0) throw std::invalid_argument("circle reference needs radius > 0, omega != 0");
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

StraightLineReference::StraightLineReference(double x0, double y0, double heading, double speed)
    : x0_(x0), y0_(y0), heading_(heading), speed_(speed) {}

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
  ReferenceFactory f;
  f.name = "epicycle";
  f.summary = "the epicycle of eq. (55)";
  auto scale = real_param("scale", "0.2", "epicycle: overall scale (0.2 in eq. 55)", "m");
  auto a1 = real_param("a1", "20", "epicycle: main amplitude (20 in eq. 55)");
  auto a2 = real_param("a2", "1.2", "epicycle: second amplitude (1.2 in eq. 55)");
  auto w1 = real_param("w1", "6/50", "epicycle: main rate (6/50 in eq. 55)", "rad/s");
  auto w2 = real_param("w2", "30/50", "epicycle: second rate (30/50 in eq. 55)", "rad/s");
  // A2 = 0 leaves the main circle alone: its rate w2 then acts on nothing.
  f.parameters = {above(scale, 0.0), above(a1, 0.0), above(a2, 0.0, false), above(w1, 0.0),
                  used_when(above(w2, 0.0, false), {{unless("a2", {"0"})}})};
  f.create = [](const ParameterView& p) -> std::unique_ptr<Reference> {
    return std::make_unique<EpicycleReference>(p.real("scale"), p.real("a1"), p.real("a2"), p.real("w1"),
                                               p.real("w2"));
  };
  return f;
}

ReferenceFactory circle_factory() {
  ReferenceFactory f;
  f.name = "circle";
  f.summary = "a circle travelled at a constant angular rate";
  auto radius = real_param("radius", "5", "circle: radius", "m");
  f.parameters = {real_param("center_x", "0", "circle: centre x", "m"),
                  real_param("center_y", "0", "circle: centre y", "m"),
                  above(radius, 0.0),
                  real_param("omega", "0.1", "circle: angular rate, sign = direction", "rad/s"),
                  real_param("phase", "0", "circle: initial angle", "rad")};
  f.create = [](const ParameterView& p) -> std::unique_ptr<Reference> {
    return std::make_unique<CircleReference>(p.real("center_x"), p.real("center_y"), p.real("radius"),
                                             p.real("omega"), p.real("phase"));
  };
  return f;
}

ReferenceFactory line_factory() {
  ReferenceFactory f;
  f.name = "line";
  f.summary = "a straight line at a constant speed";
  f.parameters = {real_param("x0", "0", "line: start x", "m"), real_param("y0", "0", "line: start y", "m"),
                  real_param("heading", "0", "line: heading", "rad"),
                  real_param("speed", "0.5", "line: speed", "m/s")};
  f.create = [](const ParameterView& p) -> std::unique_ptr<Reference> {
    return std::make_unique<StraightLineReference>(p.real("x0"), p.real("y0"), p.real("heading"), p.real("speed"));
  };
  return f;
}

}  // namespace

USVTRACK_REGISTER_REFERENCE(epicycle_factory)
USVTRACK_REGISTER_REFERENCE(circle_factory)
USVTRACK_REGISTER_REFERENCE(line_factory)

}  // namespace usv
