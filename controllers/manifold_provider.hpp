#pragma once
// A controller built on the predefined-time manifold of section 4.1 exposes it, so that the
// stability claims of section 4 (Theorems 1-3) can be checked from the outside without
// knowing the concrete law: X, X_dot, s and s_dot (eq. 29) are the manifold's.
#include "usvtrack/controllers/predefined_time_manifold.hpp"
#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

class ManifoldProvider {
 public:
  virtual ~ManifoldProvider() = default;
  virtual const PredefinedTimeManifold& manifold() const = 0;
};

}  // namespace usv
USVTRACK_API_END
