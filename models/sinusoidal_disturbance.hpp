#pragma once
// The body-frame disturbance of eq. (54):
//   d = [A sin(w t), A (1 - cos(w t)), c t]   with A = 10, w = 0.04, c = 0.04 in the paper.
#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/parameter_struct.hpp"

USVTRACK_API_BEGIN
namespace usv {

// The [sinusoid] keys.
struct SinusoidParameters {
  double amplitude = 10.0;
  double frequency = 0.04;
  double yaw_rate = 0.04;

  template <class Archive>
  void serialize(Archive& a) {
    a.real("amplitude", amplitude, "10", "A in eq. (54)", "N").at_least(0);
    // A = 0 leaves the yaw moment c t alone: the frequency then acts on nothing.
    a.real("frequency", frequency, "0.04", "w in eq. (54)", "rad/s").at_least(0).used_when({{unless("amplitude", {"0"})}});
    a.real("yaw_rate", yaw_rate, "0.04", "c in eq. (54): the yaw moment grows as c t", "N m/s");
  }
};

class SinusoidalDisturbance final : public Disturbance {
 public:
  explicit SinusoidalDisturbance(const SinusoidParameters& p = {}) : p_(p) {}
  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override;

 private:
  SinusoidParameters p_;
};

}  // namespace usv
USVTRACK_API_END
