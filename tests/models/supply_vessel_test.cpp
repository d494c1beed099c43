#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/types.hpp"
#include "usvtrack/models/supply_vessel.hpp"

using namespace usv;

TEST_CASE("the supply vessel's M and D are the source's Bis-system matrices scaled by m, L and g") {
  const SupplyVessel vessel;
  const Mat3& m = vessel.inertia();
  const Mat3& d = vessel.damping();
  // By hand from vehicles/supply.py: m = 6e6 kg, L = 76.2 m, g = 9.81 m/s^2, T^-1 = diag(1, 1, L).
  CHECK(m(0, 0) == Approx(6.7644e6).epsilon(1e-14));            // 6e6 * 1.1274
  CHECK(m(1, 1) == Approx(11.3412e6).epsilon(1e-14));           // 6e6 * 1.8902
  CHECK(m(1, 2) == Approx(-34015680.0).epsilon(1e-14));         // 6e6 * -0.0744 * 76.2
  CHECK(m(2, 1) == Approx(-34015680.0).epsilon(1e-14));
  CHECK(m(2, 2) == Approx(4452378192.0).epsilon(1e-14));        // 6e6 * 0.1278 * 76.2^2
  CHECK(m(0, 1) == 0.0);
  CHECK(m(0, 2) == 0.0);
  const double scale = 6e6 * std::sqrt(9.81 / 76.2);            // m sqrt(g / L) = 2152822.72... kg/s
  CHECK(scale == Approx(2152822.72).epsilon(1e-8));
  CHECK(d(0, 0) == Approx(scale * 0.0358).epsilon(1e-14));
  CHECK(d(1, 1) == Approx(scale * 0.1183).epsilon(1e-14));
  CHECK(d(1, 2) == Approx(scale * -0.0124 * 76.2).epsilon(1e-14));
  CHECK(d(2, 1) == Approx(scale * -0.0041 * 76.2).epsilon(1e-14));  // D is not symmetric in the source
  CHECK(d(2, 2) == Approx(scale * 0.0308 * 76.2 * 76.2).epsilon(1e-14));
  // Back to the Bis system: M'' = T M T / m, D'' = T D T / (m sqrt(g/L)).
  const Mat3 t = Vec3(1.0, 1.0, 1.0 / 76.2).asDiagonal();
  const Mat3 m_bis = t * m * t / 6e6;
  const Mat3 d_bis = t * d * t / scale;
  CHECK((m_bis - SupplyVesselData{}.inertia_bis).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((d_bis - SupplyVesselData{}.damping_bis).cwiseAbs().maxCoeff() < 1e-15);
  // The model is linear and has no Coriolis terms: the same at rest and under way.
  const RigidBodyTerms at_rest = vessel.at(0.0, Vec3::Zero());
  const RigidBodyTerms under_way = vessel.at(100.0, Vec3(2.0, 0.3, 0.01));
  CHECK(at_rest.damping == under_way.damping);
  CHECK(under_way.coriolis == Mat3::Zero());
  CHECK(under_way.inertia == m);
}
