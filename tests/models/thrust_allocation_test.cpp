#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "usvtrack/core/types.hpp"
#include "usvtrack/models/thrust_allocation.hpp"

using namespace usv;

namespace {

Thruster fixed(const char* name, double x, double y, double angle_deg, double lo, double hi, double weight = 1.0) {
  Thruster t;
  t.name = name;
  t.x = x;
  t.y = y;
  t.angle = angle_deg * pi / 180.0;
  t.force_min = lo;
  t.force_max = hi;
  t.weight = weight;
  return t;
}

Thruster azimuth(const char* name, double x, double y, double hi, double weight = 1.0) {
  Thruster t = fixed(name, x, y, 0.0, 0.0, hi, weight);
  t.type = ThrusterType::azimuth;
  return t;
}

// Two main propellers aft at y = +-2 and a bow tunnel thruster at x = 5 (asymmetric astern limit).
ThrusterLayout three_thrusters(double limit = 100.0) {
  return {fixed("port", -4, -2, 0, -0.5 * limit, limit, 1.0), fixed("starboard", -4, 2, 0, -0.5 * limit, limit, 2.0),
          fixed("bow", 5, 0, 90, -limit, limit, 4.0)};
}

ThrusterLayout four_with_azimuth(double limit = 100.0) {
  return {fixed("port", -4, -2, 0, -0.5 * limit, limit, 1.0), fixed("starboard", -4, 2, 0, -0.5 * limit, limit, 2.0),
          fixed("bow", 5, 0, 90, -limit, limit, 4.0), azimuth("aft", -3, 0, 0.8 * limit, 0.5)};
}

Eigen::MatrixXd weights(const ThrusterLayout& layout) {
  std::vector<double> w;
  for (const auto& t : layout)
    for (std::size_t k = 0; k < t.components(); ++k) w.push_back(t.weight);
  return Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size())).asDiagonal();
}

}  // namespace

TEST_CASE("the configuration matrix of a three-thruster layout is the hand-computed one") {
  const ThrustAllocation a(three_thrusters(), Vec3::Ones());
  Eigen::Matrix3d expected;
  // columns [cos a, sin a, x sin a - y cos a]: port (-4, -2, 0), starboard (-4, 2, 0), bow (5, 0, 90 deg)
  expected << 1, 1, 0,  //
      0, 0, 1,          //
      2, -2, 5;
  REQUIRE(a.components() == 3);
  CHECK((a.configuration() - expected).cwiseAbs().maxCoeff() < 1e-15);
  // An azimuth thruster at (-3, 0) adds two columns, [1, 0, 0] and [0, 1, -3].
  const ThrustAllocation b(four_with_azimuth(), Vec3::Ones());
  REQUIRE(b.components() == 5);
  CHECK((b.configuration().col(3) - Vec3(1, 0, 0)).norm() == 0.0);
  CHECK((b.configuration().col(4) - Vec3(0, 1, -3)).norm() == 0.0);
  // The attainable extremes per axis: surge 100 + 100 + 80 ahead, 50 + 50 + 80 astern.
  CHECK(b.most_positive()[0] == Approx(280));
  CHECK(b.most_negative()[0] == Approx(-180));
}

TEST_CASE("a feasible tau is reproduced exactly by the weighted least-norm allocation") {
  for (const auto& layout : {three_thrusters(), four_with_azimuth()}) {
    const ThrustAllocation a(layout, Vec3::Ones());
    const Eigen::MatrixXd b = a.configuration();
    const Eigen::MatrixXd w_inv = weights(layout).inverse();
    // The generalised inverse f = W^-1 B' (B W^-1 B')^-1 tau, in closed form.
    const Eigen::MatrixXd pinv = w_inv * b.transpose() * (b * w_inv * b.transpose()).inverse();
    for (const Vec3& tau : {Vec3(30, 10, 20), Vec3(-20, -15, 40), Vec3(0, 0, 0), Vec3(1e-3, -2e-3, 5e-3)}) {
      const AllocationResult r = a.allocate(tau);
      CHECK(r.attainable);
      CHECK((r.delivered - tau).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + tau.cwiseAbs().maxCoeff()));
      const Eigen::VectorXd f = r.forces;
      const Eigen::VectorXd expected = pinv * tau;
      CHECK((f - expected).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("a feasible tau that saturates a thruster is still exact and meets the optimality conditions") {
  const ThrusterLayout layout = four_with_azimuth();
  const ThrustAllocation a(layout, Vec3::Ones());
  const Eigen::MatrixXd b = a.configuration();
  const Eigen::MatrixXd w = weights(layout);
  const Eigen::MatrixXd w_inv = w.inverse();
  // Astern and a turn: more than the pseudo-inverse's share fits in the port propeller's astern limit (-50).
  const Vec3 tau(-100, 0, -400);
  const Eigen::VectorXd unconstrained = w_inv * b.transpose() * (b * w_inv * b.transpose()).inverse() * tau;
  REQUIRE(unconstrained[0] < -50.0);
  const AllocationResult r = a.allocate(tau);
  CHECK(r.attainable);
  CHECK((r.delivered - tau).cwiseAbs().maxCoeff() <= 1e-12 * 400);
  const Eigen::VectorXd f = r.forces;
  CHECK(f[0] >= -50.0 - 1e-12);
  // KKT of min (1/2) f'Wf s.t. Bf = tau within the limits: W f = B' lambda on the free components;
  // a fixed thruster on its lower limit has (W f - B' lambda) >= 0 (the cost falls only outward),
  // on its upper limit <= 0.
  std::vector<Eigen::Index> free_idx, lower, upper;
  for (Eigen::Index k = 0; k < 3; ++k) {
    const Thruster& th = layout[static_cast<std::size_t>(k)];
    if (f[k] <= th.force_min + 1e-9)
      lower.push_back(k);
    else if (f[k] >= th.force_max - 1e-9)
      upper.push_back(k);
    else
      free_idx.push_back(k);
  }
  REQUIRE(f.segment<2>(3).norm() < layout[3].force_max);  // the azimuth thruster is free here
  free_idx.push_back(3);
  free_idx.push_back(4);
  REQUIRE(!lower.empty());
  Eigen::MatrixXd bf(3, static_cast<Eigen::Index>(free_idx.size()));
  Eigen::VectorXd gf(bf.cols());
  for (Eigen::Index k = 0; k < bf.cols(); ++k) {
    bf.col(k) = b.col(free_idx[static_cast<std::size_t>(k)]);
    gf[k] = (w * f)[free_idx[static_cast<std::size_t>(k)]];
  }
  REQUIRE(Eigen::FullPivLU<Eigen::MatrixXd>(bf).rank() == 3);
  const Vec3 lambda = bf.transpose().colPivHouseholderQr().solve(gf);
  CHECK((bf.transpose() * lambda - gf).cwiseAbs().maxCoeff() < 1e-9 * gf.cwiseAbs().maxCoeff());
  for (const auto k : lower) CHECK((w * f)[k] - b.col(k).dot(lambda) >= -1e-9 * gf.cwiseAbs().maxCoeff());
  for (const auto k : upper) CHECK((w * f)[k] - b.col(k).dot(lambda) <= 1e-9 * gf.cwiseAbs().maxCoeff());
}

TEST_CASE("an infeasible tau saturates thrusters and the delivered force is the nearest attainable in the weighted sense") {
  const ThrusterLayout layout = four_with_azimuth();
  const Vec3 q(1.0, 2.0, 0.5);
  const ThrustAllocation a(layout, q);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> big(-800.0, 800.0);
  int infeasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 tau(big(rng), big(rng), big(rng));
    const AllocationResult r = a.allocate(tau);
    // Every thruster within its limits.
    for (std::size_t i = 0, k = 0; i < layout.size(); ++i) {
      if (layout[i].type == ThrusterType::fixed) {
        CHECK(r.forces[static_cast<Eigen::Index>(k)] >= layout[i].force_min - 1e-9);
        CHECK(r.forces[static_cast<Eigen::Index>(k)] <= layout[i].force_max + 1e-9);
      } else {
        CHECK(r.forces.segment<2>(static_cast<Eigen::Index>(k)).norm() <= layout[i].force_max * (1 + 1e-12));
      }
      k += layout[i].components();
    }
    if (r.attainable) continue;
    ++infeasible;
    CHECK((r.delivered - tau).norm() > 1.0);
    // Optimality of min r'Qr over the attainable set: each thruster's force maximises g_i . f_i over
    // its limits, g_i = B_i' Q r (the direction in which the shortfall falls fastest): a fixed
    // thruster at force_max when g > 0, at force_min when g < 0; an azimuth thruster at full force
    // along g_i. A thruster with g_i ~ 0 may be anywhere. The penalised solve meets these to about
    // 1e-5 of the scale of g (thrust_allocation.hpp).
    const Vec3 residual = tau - r.delivered;
    const Vec3 qr = q.cwiseProduct(residual);
    const double g_scale = a.configuration().cwiseAbs().maxCoeff() * qr.norm();
    for (std::size_t i = 0, k = 0; i < layout.size(); ++i) {
      const auto ki = static_cast<Eigen::Index>(k);
      const Thruster& th = layout[i];
      if (th.type == ThrusterType::fixed) {
        const double g = a.configuration().col(ki).dot(qr);
        if (g > 1e-4 * g_scale) CHECK(r.forces[ki] == Approx(th.force_max).epsilon(1e-6));
        if (g < -1e-4 * g_scale) CHECK(r.forces[ki] == Approx(th.force_min).epsilon(1e-6));
      } else {
        const Eigen::Vector2d g = a.configuration().middleCols<2>(ki).transpose() * qr;
        if (g.norm() > 1e-4 * g_scale) {
          const Eigen::Vector2d best = th.force_max * g.normalized();
          CHECK((r.forces.segment<2>(ki) - best).norm() <= 1e-4 * th.force_max);
        }
      }
      k += th.components();
    }
    // And no attainable force is nearer: the delivered force beats every vertex-like probe.
    const double cost = residual.dot(qr);
    for (int probe = 0; probe < 20; ++probe) {
      const Vec3 other = a.allocate(Vec3(big(rng), big(rng), big(rng)) * 0.2).delivered;  // attainable forces
      const Vec3 d = tau - other;
      CHECK(d.dot(q.cwiseProduct(d)) >= cost * (1 - 1e-9));
    }
  }
  CHECK(infeasible > 10);  // the draws reach well past the limits
}
