#include <catch2/catch.hpp>

#include <cmath>

#include "usvtrack/core/disturbance_registry.hpp"
#include "usvtrack/core/parameter_struct.hpp"
#include "usvtrack/models/sinusoidal_disturbance.hpp"
#include "usvtrack/studies/setup/scenario.hpp"

using namespace usv;

TEST_CASE("the sinusoid is eq. (54) and, like no load at all, reports no diagnostics: it runs the same everywhere") {
  const ParameterValues v = load_scenario_values(USVTRACK_SOURCE_DIR "/configs/paper-5.1.ini", {});
  const auto sinusoid = DisturbanceRegistry::instance().find("sinusoid")->create(ParameterView(v, "sinusoid."));
  const Vec3 d = sinusoid->force(10.0, Vec3::Zero(), Vec3::Zero());
  CHECK(d[0] == Approx(10.0 * std::sin(0.4)));
  CHECK(d[1] == Approx(10.0 * (1.0 - std::cos(0.4))));
  CHECK(d[2] == Approx(0.4));
  CHECK(sinusoid->diagnostics().empty());
  CHECK(NoDisturbance{}.diagnostics().empty());
}

TEST_CASE("the sinusoid's struct has as its own defaults the paper's A, w and c it declares to the schema") {
  const SinusoidParameters declared = default_parameters<SinusoidParameters>();
  CHECK(parameter_texts(SinusoidParameters{}, "") == parameter_texts(declared, ""));
  CHECK(declared.amplitude == 10.0);
  const Vec3 d = SinusoidalDisturbance(SinusoidParameters{2.0, 0.5, -1.0}).force(3.0, Vec3::Zero(), Vec3::Zero());
  CHECK(d[0] == Approx(2.0 * std::sin(1.5)));
  CHECK(d[1] == Approx(2.0 * (1.0 - std::cos(1.5))));
  CHECK(d[2] == Approx(-3.0));
}
