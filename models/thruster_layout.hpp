#pragma once
// A vessel's thrusters: where each sits in the body frame, which way it pushes, and what it can
// give. A fixed thruster (a main propeller, a tunnel thruster) pushes along one direction with a
// force in [force_min, force_max] (a propeller gives less astern than ahead: the limits may be
// asymmetric); an azimuth thruster turns, and is written in the extended thrust configuration as
// two orthogonal force components (f_x, f_y) of magnitude at most force_max (Fossen 2021, Handbook
// of Marine Craft Hydrodynamics and Motion Control, 2nd ed., sec. 11.2).
//
// A layout is read from a small CSV file (one thruster a row, '#' starts a comment line):
//   name,type,x,y,angle,force_min,force_max,force_rate,angle_rate,weight
// x, y in m (body frame, x forward, y to starboard); angle in degrees from the x axis toward y (the
// direction of positive thrust of a fixed thruster, the initial angle of an azimuth thruster);
// forces in N; force_rate in N/s and angle_rate in deg/s (empty: no limit); weight > 0 (empty: 1),
// the cost of the thruster's force in the allocation's least squares.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

enum class ThrusterType { fixed, azimuth };

struct Thruster {
  std::string name;
  ThrusterType type = ThrusterType::fixed;
  double x = 0.0, y = 0.0;  // l_x, l_y (m)
  double angle = 0.0;       // rad: the fixed direction, or the azimuth angle at t = 0
  double force_min = 0.0;   // N; 0 for an azimuth thruster (its force is a magnitude)
  double force_max = 0.0;   // N, > force_min
  double force_rate = std::numeric_limits<double>::infinity();  // |df/dt| at most (N/s)
  double angle_rate = std::numeric_limits<double>::infinity();  // |d alpha/dt| at most (rad/s), azimuth only
  double weight = 1.0;

  std::size_t components() const { return type == ThrusterType::azimuth ? 2 : 1; }
};

// At most this many thrusters: the allocation works in fixed-size storage (it runs in every
// right-hand side and must not allocate); no vessel of this tool's class has more.
inline constexpr std::size_t max_thrusters = 16;

using ThrusterLayout = std::vector<Thruster>;

// The columns of the extended thrust configuration matrix B of one thruster: a fixed thruster's
// one column [cos a, sin a, x sin a - y cos a], an azimuth thruster's two [1, 0, -y] and [0, 1, x]
// (for f_x and f_y), so that tau = B f with N = x F_y - y F_x.
Vec3 fixed_thruster_column(double x, double y, double angle);

// The layout of a CSV file as above. Throws ConfigError naming the file, the line, the column and
// what is allowed: a missing or repeated name, an unknown type, a number that does not read, a
// force_max not above force_min, an azimuth thruster with force_min != 0 or a fixed one with an
// angle_rate, a rate or weight not positive, more than max_thrusters rows, no row, and a layout
// that cannot push in some direction of (X, Y, N) (B of rank below 3: the vessel would not be fully
// actuated).
ThrusterLayout parse_thruster_layout(const std::string& text, const std::string& path);
ThrusterLayout read_thruster_layout(const std::string& path);

// The most a layout's thrust file may hold: a few hundred bytes a thruster.
inline constexpr std::size_t thruster_file_max_bytes = 1 << 16;

}  // namespace usv
USVTRACK_API_END
