#include "usvtrack/models/thrust_allocation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace usv {

namespace {

// The Newton iterations of one solve: the dual is piecewise quadratic, so a solve that can converge
// does so in a few (one while no limit is reached); the attainable case that needs more is rare and
// ends within this.
constexpr int max_newton_iterations = 60;
// A residual below this fraction of the layout's force per axis is zero: the rounding of B f. With a
// penalty the free thrusters' forces are B_i' y / (eps w_i), so y's rounding reaches them magnified by
// 1/eps: that residual is zero at a looser fraction.
constexpr double residual_tolerance = 1e-13;
constexpr double penalised_residual_tolerance = 1e-9;
// The relative penalty of an unattainable tau: the delivered force is the nearest attainable one to
// about this fraction of the thrusters' forces.
constexpr double relative_penalty = 1e-10;

}  // namespace

ThrustAllocation::ThrustAllocation(ThrusterLayout layout, Vec3 axis_weights) : layout_(std::move(layout)), q_(axis_weights) {
  if (layout_.empty() || layout_.size() > max_thrusters)
    throw std::invalid_argument("a thrust allocation needs 1 to " + std::to_string(max_thrusters) + " thrusters");
  for (int j = 0; j < 3; ++j)
    if (!(q_[j] > 0.0) || !std::isfinite(q_[j])) throw std::invalid_argument("allocation axis weights must be positive");
  std::size_t n = 0;
  for (std::size_t i = 0; i < layout_.size(); ++i) {
    first_[i] = n;
    n += layout_[i].components();
  }
  b_.resize(3, static_cast<Eigen::Index>(n));
  double w_max = 0.0;
  for (std::size_t i = 0; i < layout_.size(); ++i) {
    const Thruster& th = layout_[i];
    if (!(th.weight > 0.0) || !(th.force_max > th.force_min))
      throw std::invalid_argument("thruster '" + th.name + "': weight > 0 and force_max > force_min are needed");
    w_max = std::max(w_max, th.weight);
    const auto k = static_cast<Eigen::Index>(first_[i]);
    if (th.type == ThrusterType::fixed) {
      b_.col(k) = fixed_thruster_column(th.x, th.y, th.angle);
    } else {
      b_.col(k) = Vec3(1.0, 0.0, -th.y);
      b_.col(k + 1) = Vec3(0.0, 1.0, th.x);
    }
  }
  // The support of the attainable set along each axis, both ways.
  for (int j = 0; j < 3; ++j) {
    double up = 0.0, down = 0.0;
    for (std::size_t i = 0; i < layout_.size(); ++i) {
      const Thruster& th = layout_[i];
      const auto k = static_cast<Eigen::Index>(first_[i]);
      if (th.type == ThrusterType::fixed) {
        const double c = b_(j, k);
        up += std::max(c * th.force_min, c * th.force_max);
        down += std::min(c * th.force_min, c * th.force_max);
      } else {
        const double reach = th.force_max * std::hypot(b_(j, k), b_(j, k + 1));
        up += reach;
        down -= reach;
      }
    }
    most_positive_[j] = up;
    most_negative_[j] = down;
    scale_[j] = std::max({up, -down, 1e-300});
  }
  // eps Q^-1 lambda is a force: with lambda ~ w f, eps ~ relative_penalty * q / w makes the
  // penalty's share of the shortfall about relative_penalty of the forces, axis by axis the
  // smallest (the axis the weights make cheapest).
  eps_ = relative_penalty * q_.minCoeff() / w_max;
}

void ThrustAllocation::project(const Vec3& y, double scale, ThrusterForces& f, Mat3* curvature) const {
  const Vec3 lambda = y / scale;
  f.resize(b_.cols());
  if (curvature) curvature->setZero();
  for (std::size_t i = 0; i < layout_.size(); ++i) {
    const Thruster& th = layout_[i];
    const auto k = static_cast<Eigen::Index>(first_[i]);
    const double w = th.weight;
    if (th.type == ThrusterType::fixed) {
      const Vec3 col = b_.col(k);
      const double g = col.dot(lambda) / w;
      f[k] = std::clamp(g, th.force_min, th.force_max);
      // On its limit (inclusive) a thruster still counts as free: the first step from lambda = 0 then
      // moves a thruster whose range starts at 0.
      if (curvature && g >= th.force_min && g <= th.force_max) *curvature += col * col.transpose() / (scale * w);
    } else {
      const Eigen::Matrix<double, 3, 2> cols = b_.middleCols<2>(k);
      const Eigen::Vector2d g = cols.transpose() * lambda / w;
      const double norm = g.norm();
      if (norm <= th.force_max) {
        f.segment<2>(k) = g;
        if (curvature) *curvature += cols * cols.transpose() / (scale * w);
      } else {
        const Eigen::Vector2d unit = g / norm;
        f.segment<2>(k) = th.force_max * unit;
        if (curvature) {
          // The projection onto the circle: its derivative is (R / |g|)(I - u u').
          const Eigen::Matrix2d jac = (th.force_max / norm) * (Eigen::Matrix2d::Identity() - unit * unit.transpose());
          *curvature += cols * jac * cols.transpose() / (scale * w);
        }
      }
    }
  }
}

double ThrustAllocation::dual_value(const Vec3& y, double scale, const Vec3& tau, double eps,
                                    const ThrusterForces& f) const {
  double value = y.dot(tau) - 0.5 * (eps / scale) * y.cwiseQuotient(q_).dot(y);
  for (std::size_t i = 0; i < layout_.size(); ++i) {
    const Thruster& th = layout_[i];
    const auto k = static_cast<Eigen::Index>(first_[i]);
    const auto n = static_cast<Eigen::Index>(th.components());
    const auto fi = f.segment(k, n);
    value += 0.5 * scale * th.weight * fi.squaredNorm() - (b_.middleCols(k, n).transpose() * y).dot(fi);
  }
  return value;
}

bool ThrustAllocation::solve(const Vec3& tau, double eps, Vec3& y, AllocationResult& out) const {
  const double scale = eps > 0.0 ? eps : 1.0;  // lambda = y / scale
  const double penalty = eps / scale;          // of Q^-1 y in the residual: 1 with eps > 0, else 0
  ThrusterForces f, trial;
  Mat3 curvature;
  const Vec3 tolerance = (eps > 0.0 ? penalised_residual_tolerance : residual_tolerance) * (scale_ + tau.cwiseAbs());
  auto residual_of = [&](const Vec3& at, const ThrusterForces& forces) -> Vec3 {
    return tau - b_ * forces - penalty * at.cwiseQuotient(q_);
  };
  project(y, scale, f, &curvature);
  Vec3 residual = residual_of(y, f);
  double value = dual_value(y, scale, tau, eps, f);
  for (int it = 0; it < max_newton_iterations; ++it) {
    out.iterations = it;
    if ((residual.cwiseAbs().array() <= tolerance.array()).all()) {
      out.forces = f;
      return true;
    }
    Mat3 a = curvature;
    a.diagonal() += penalty * q_.cwiseInverse();
    // Too few free thrusters to span (X, Y, N) at eps = 0: a small ridge keeps the step finite (it
    // points where the dual rises; the line search decides how far).
    Eigen::LDLT<Mat3> ldlt(a);
    const double ridge = 1e-12 * std::max(a.diagonal().maxCoeff(), 1e-300);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > ridge)) {
      a.diagonal().array() += ridge;
      ldlt.compute(a);
    }
    Vec3 step = ldlt.solve(residual);
    if (!step.allFinite() || !(residual.dot(step) > 0.0)) step = residual;
    double t = 1.0;
    bool moved = false;
    for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
      const Vec3 next = y + t * step;
      project(next, scale, trial, nullptr);
      const double v = dual_value(next, scale, tau, eps, trial);
      if (v >= value + 1e-4 * t * residual.dot(step)) {
        y = next;
        value = v;
        moved = true;
        break;
      }
    }
    if (!moved || !y.allFinite()) break;
    project(y, scale, f, &curvature);
    residual = residual_of(y, f);
  }
  out.forces = f;
  return (residual.cwiseAbs().array() <= tolerance.array()).all();
}

AllocationResult ThrustAllocation::allocate(const Vec3& tau) const {
  AllocationResult out;
  Vec3 y = Vec3::Zero();
  if (!solve(tau, 0.0, y, out)) {
    out.attainable = false;
    // Continuation down to eps_; each dual is strictly concave, and f is within the limits whatever
    // a solve did.
    y.setZero();
    int iterations = 0;
    for (double eps = eps_ * 1e8; eps >= eps_ * 0.5; eps *= 1e-2) {
      solve(tau, eps, y, out);
      iterations += out.iterations;
    }
    out.iterations = iterations;
  }
  out.delivered = b_ * out.forces;
  return out;
}

}  // namespace usv
