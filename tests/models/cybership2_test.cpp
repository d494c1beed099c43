#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/models/cybership2.hpp"

using namespace usv;

TEST_CASE("Cybership II's inertia matrix follows eq. (3) with the published parameters") {
  const CybershipII ship;
  const Mat3 m = ship.at(0.0, Vec3::Zero()).inertia;
  CHECK(m(0, 0) == Approx(25.8));           // m - X_udot
  CHECK(m(1, 1) == Approx(33.8));           // m - Y_vdot
  CHECK(m(1, 2) == Approx(23.8 * 0.046));   // m x_g - Y_rdot
  CHECK(m(2, 1) == Approx(23.8 * 0.046));   // m x_g - N_vdot
  CHECK(m(2, 2) == Approx(2.76));           // I_z - N_rdot
}

TEST_CASE("C(nu) is skew-symmetric, so it does no work: nu^T C(nu) nu = 0") {
  const CybershipII ship(CybershipParameters{}, ParameterVariation{true, 0.2});
  for (const Vec3& nu : {Vec3(0.3, -0.2, 0.5), Vec3(-1.0, 0.7, -0.1), Vec3(2.0, 0.0, 3.0)}) {
    for (double t : {0.0, 3.7, 21.0}) {
      const Mat3 c = ship.at(t, nu).coriolis;
      CHECK((c + c.transpose()).norm() == Approx(0.0).margin(1e-14));
      CHECK(nu.dot(c * nu) == Approx(0.0).margin(1e-12));
    }
  }
}

TEST_CASE("the symmetric part of D(0) is indefinite for Cybership II") {
  const CybershipII ship;
  const Mat3 d = ship.at(0.0, Vec3::Zero()).damping;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (d + d.transpose()));
  CHECK(eig.eigenvalues().minCoeff() < 0.0);
  CHECK(eig.eigenvalues().maxCoeff() > 0.0);
}

TEST_CASE("the parameter variations of eq. (56) scale the listed entries by 1 + 0.2 sin(...)") {
  const CybershipII nominal;
  const CybershipII actual(CybershipParameters{}, ParameterVariation{true, 0.2});
  const Vec3 nu(0.4, -0.1, 0.2);
  for (double t : {0.0, 1.3, 17.0, 40.0}) {
    const auto n = nominal.at(t, nu), a = actual.at(t, nu);
    CHECK(a.inertia(0, 0) / n.inertia(0, 0) == Approx(1.0 + 0.2 * std::sin(0.1 * t)));
    CHECK(a.inertia(1, 1) / n.inertia(1, 1) == Approx(1.0 + 0.2 * std::sin(0.2 * t + pi / 4)));
    CHECK(a.inertia(1, 2) / n.inertia(1, 2) == Approx(1.0 + 0.2 * std::sin(0.1 * t + pi / 3)));
    CHECK(a.inertia(2, 2) / n.inertia(2, 2) == Approx(1.0 + 0.2 * std::sin(0.1 * t + pi / 6)));
    CHECK(a.inertia(2, 1) == n.inertia(2, 1));  // m32 is not listed in eq. (56)
    CHECK(a.damping(0, 0) / n.damping(0, 0) == Approx(1.0 + 0.2 * std::sin(0.1 * t + pi / 3)));
    CHECK(a.damping(1, 1) / n.damping(1, 1) == Approx(1.0 + 0.2 * std::sin(0.2 * t + pi / 2)));
    CHECK(a.damping(1, 2) / n.damping(1, 2) == Approx(1.0 + 0.2 * std::sin(0.2 * t)));
    CHECK(a.damping(2, 1) / n.damping(2, 1) == Approx(1.0 + 0.2 * std::sin(0.2 * t + pi / 6)));
    CHECK(a.damping(2, 2) == n.damping(2, 2));
  }
}

TEST_CASE("the [vessel] keys of cybership2 default to eq. (56) at 0.2, and none turns the variations off") {
  const CybershipVesselParameters declared = default_parameters<CybershipVesselParameters>();
  CHECK(parameter_texts(CybershipVesselParameters{}, "vessel.") == parameter_texts(declared, "vessel."));
  CHECK(declared.variation().enabled);
  CHECK(declared.variation().scale == 0.2);
  CybershipVesselParameters off = declared;
  off.uncertainty = Uncertainty::none;
  CHECK_FALSE(off.variation().enabled);
  CHECK(parameter_texts(off, "vessel.").at("vessel.uncertainty") == "none");
}
