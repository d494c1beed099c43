#pragma once
// A reference trajectory eta_d(t) with analytic first and second derivatives.
// Heading references are continuous: psi_d never jumps by 2*pi.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/types.hpp"

USVTRACK_API_BEGIN
namespace usv {

struct ReferenceSample {
  Vec3 position;      // eta_d
  Vec3 velocity;      // eta_d_dot
  Vec3 acceleration;  // eta_d_ddot
};

class Reference {
 public:
  virtual ~Reference() = default;
  virtual ReferenceSample at(double t) const = 0;
};

}  // namespace usv
USVTRACK_API_END
