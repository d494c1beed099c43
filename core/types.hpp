#pragma once
// Fixed-size vectors of the paper's 3-DOF notation: [x, y, psi] (earth frame) and
// [u, v, r] (body frame).
#include <Eigen/Dense>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr double pi = 3.14159265358979323846;

}  // namespace usv
USVTRACK_API_END
