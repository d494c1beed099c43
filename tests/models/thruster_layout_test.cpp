#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/thruster_layout.hpp"

using namespace usv;

namespace {
const std::string header = "name,type,x,y,angle,force_min,force_max,force_rate,angle_rate,weight\n";

std::string refusal(const std::string& text) {
  try {
    parse_thruster_layout(text, "layout.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a thruster layout file reads each thruster with its limits, in SI units and radians") {
  const ThrusterLayout layout = parse_thruster_layout(
      "# a comment\n" + header +
          "main,fixed,-30,5,0,-1e5,2e5,5e4,,3.2*3.2/(31.2*31.2)\n"
          "pod,azimuth,-20,0,90,0,1.5e5,2e4,10,\n"
          "bow,fixed,25,0,90,-8e4,8e4,,,2\n",
      "layout.csv");
  REQUIRE(layout.size() == 3);
  CHECK(layout[0].name == "main");
  CHECK(layout[0].type == ThrusterType::fixed);
  CHECK(layout[0].force_min == -1e5);
  CHECK(layout[0].force_max == 2e5);
  CHECK(layout[0].force_rate == 5e4);
  CHECK(layout[0].weight == Approx(3.2 * 3.2 / (31.2 * 31.2)));
  CHECK_FALSE(std::isfinite(layout[0].angle_rate));
  CHECK(layout[1].type == ThrusterType::azimuth);
  CHECK(layout[1].angle == Approx(pi / 2));
  CHECK(layout[1].angle_rate == Approx(10 * pi / 180));
  CHECK(layout[1].weight == 1.0);  // empty: 1
  CHECK_FALSE(std::isfinite(layout[2].force_rate));
  CHECK(layout[2].weight == 2.0);
  // N = x F_y - y F_x: a thruster at (-30, 5) pushing ahead turns the bow to port.
  const Vec3 col = fixed_thruster_column(-30, 5, 0);
  CHECK(col[0] == 1.0);
  CHECK(col[2] == -5.0);
}

TEST_CASE("a thruster layout file that is wrong is refused naming the line, the column and what is allowed") {
  const std::string ok_rows = "a,fixed,-30,5,0,-1e5,2e5,,,\nb,fixed,-30,-5,0,-1e5,2e5,,,\nc,fixed,20,0,90,-1e5,1e5,,,\n";
  CHECK(refusal(header + ok_rows).empty());
  CHECK_THAT(refusal(ok_rows), Catch::Contains("line 1") && Catch::Contains("expected the header"));
  CHECK_THAT(refusal(header + ok_rows + "d,tunnel,0,0,90,-1,1,,,\n"),
             Catch::Contains("line 5, column 2 (type)") && Catch::Contains("allowed: fixed, azimuth"));
  CHECK_THAT(refusal(header + ok_rows + "a,fixed,0,0,90,-1,1,,,\n"), Catch::Contains("given twice"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,0,90,1,1,,,\n"),
             Catch::Contains("column 7 (force_max)") && Catch::Contains("above force_min"));
  CHECK_THAT(refusal(header + ok_rows + "d,azimuth,0,0,90,-1,1,,,\n"), Catch::Contains("force_min must be 0"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,0,90,-1,1,,5,\n"), Catch::Contains("does not turn"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,0,90,-1,1,0,,\n"), Catch::Contains("force_rate must be > 0"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,0,90,-1,1,,,-2\n"), Catch::Contains("weight must be > 0"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,zero,90,-1,1,,,\n"),
             Catch::Contains("column 4 (y)") && Catch::Contains("not a finite number"));
  CHECK_THAT(refusal(header + ok_rows + "d,fixed,0,0,90,-1,1\n"), Catch::Contains("expected 10 comma-separated cells"));
  CHECK_THAT(refusal(header + ok_rows + "d/e,fixed,0,0,90,-1,1,,,\n"), Catch::Contains("is not allowed"));
  CHECK_THAT(refusal(header), Catch::Contains("no thruster"));
  CHECK_THAT(refusal(""), Catch::Contains("no header"));
  // Two propellers alone cannot push sideways: B has rank 2.
  CHECK_THAT(refusal(header + "a,fixed,-30,5,0,-1e5,2e5,,,\nb,fixed,-30,-5,0,-1e5,2e5,,,\n"),
             Catch::Contains("rank 2"));
  std::string many = header;
  for (int i = 0; i <= static_cast<int>(max_thrusters); ++i)
    many += "t" + std::to_string(i) + ",azimuth," + std::to_string(i) + ",0,0,0,1,,,\n";
  CHECK_THAT(refusal(many), Catch::Contains("more than 16 thrusters"));
  CHECK_THROWS_AS(read_thruster_layout("/nonexistent/layout.csv"), ConfigError);
}
