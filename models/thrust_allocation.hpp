#pragma once
// Thrust allocation: the thruster forces f that give a generalised force tau = [X, Y, N] as
// B f = tau, where B is the extended thrust configuration matrix of the layout
// (models/thruster_layout.hpp), at the least weighted cost (1/2) sum_i w_i |f_i|^2 within each
// thruster's limits (a fixed thruster's f_i in [force_min, force_max], an azimuth thruster's
// (f_x, f_y) in the disc of radius force_max).
//
// When no f within the limits gives tau, the allocation gives the attainable force nearest tau in
// the weighted norm r' Q r, r = tau - B f: what a saturated thruster cannot give the others take up
// as far as they can. Both are one convex problem,
//   min_f (1/2) f' W f + (1/(2 eps)) r' Q r,  f within the limits,
// solved through its dual, a concave function of a multiplier lambda in R^3 whose maximiser gives
// f_i = P_i(B_i' lambda / w_i), P_i the projection onto thruster i's limits (the cost is separable, so
// the inner minimisation is a projection per thruster); a Newton iteration with a backtracking line
// search finds it (the dual is piecewise quadratic: the steps are exact once the saturated set is
// found). First with eps = 0, the exact problem B f = tau (the weighted generalised inverse
// f = W^-1 B' (B W^-1 B')^-1 tau while no limit is reached); when tau is not attainable that dual
// has no maximiser, and the allocation solves again with a small eps (relative to the layout's
// scales), whose delivered force is the nearest attainable one to about 1e-5 of the forces (the test's
// measure: the optimality conditions hold to that fraction); it gets
// there by continuation, eps falling by 100 a solve from 1e-2, each solve starting where the last
// ended (in y = eps lambda = Q r, which tends to a limit as eps falls), since a Newton step from
// lambda = 0 at the smallest eps meets a dual conditioned as 1/eps.
#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/thruster_layout.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The thruster forces as components: a fixed thruster's f, an azimuth thruster's f_x and f_y, in
// layout order.
inline constexpr std::size_t max_force_components = 2 * max_thrusters;
using ThrusterForces = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_force_components, 1>;
using ConfigurationMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, max_force_components>;

struct AllocationResult {
  ThrusterForces forces;
  Vec3 delivered = Vec3::Zero();  // B f
  bool attainable = true;         // B f = tau within the limits (false: the nearest attainable force)
  int iterations = 0;
};

class ThrustAllocation {
 public:
  // axis_weights: the diagonal of Q, > 0 (the cost of a shortfall in X, Y and N).
  ThrustAllocation(ThrusterLayout layout, Vec3 axis_weights);  // throws std::invalid_argument

  // Does not allocate memory: it runs in the right-hand side.
  AllocationResult allocate(const Vec3& tau) const;

  const ThrusterLayout& layout() const { return layout_; }
  const ConfigurationMatrix& configuration() const { return b_; }  // B (3 x components)
  std::size_t components() const { return static_cast<std::size_t>(b_.cols()); }
  const Vec3& axis_weights() const { return q_; }
  // The most the thrusters give along +axis and -axis (the support of the attainable set).
  Vec3 most_positive() const { return most_positive_; }
  Vec3 most_negative() const { return most_negative_; }

 private:
  // Newton on the dual for one eps; true when its residual tau - B f - eps Q^-1 lambda vanished.
  // With eps > 0 it works in y = eps lambda (= Q r at the solution, of the size of the forces):
  // lambda itself grows as 1/eps, and the dual's value at such a lambda would lose the digits the
  // line search compares.
  // y: where it starts, and where it ended (the continuation in eps of allocate() starts each solve
  // where the last one ended).
  bool solve(const Vec3& tau, double eps, Vec3& y, AllocationResult& out) const;
  // f(lambda = y / scale) by projection, and the Jacobian term sum_i B_i J_i B_i' / (scale w_i) when wanted.
  void project(const Vec3& y, double scale, ThrusterForces& f, Mat3* curvature) const;
  // The dual's value at lambda = y / scale, times scale.
  double dual_value(const Vec3& y, double scale, const Vec3& tau, double eps, const ThrusterForces& f) const;

  ThrusterLayout layout_;
  Vec3 q_;
  ConfigurationMatrix b_;
  std::array<std::size_t, max_thrusters> first_{};  // each thruster's first component
  double eps_ = 0.0;                                // the relative penalty of the unattainable case
  Vec3 scale_ = Vec3::Ones();                       // per axis: the most the layout gives, for tolerances
  Vec3 most_positive_ = Vec3::Zero(), most_negative_ = Vec3::Zero();
};

}  // namespace usv
USVTRACK_API_END
