#pragma once
// Several disturbances acting together (waves and wind, say): their loads added, their time-series
// channels side by side in the order of the parts, their diagnostics one after the other. The parts'
// channel names must differ (each names its own: wind_x, current_u, ...).
#include <memory>
#include <string>
#include <vector>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"

USVTRACK_API_BEGIN
namespace usv {

class DisturbanceSum final : public Disturbance {
 public:
  explicit DisturbanceSum(std::vector<std::unique_ptr<Disturbance>> parts);

  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override;
  std::vector<std::string> signal_names() const override;
  void signals(double t, const Vec3& eta, const Vec3& nu, double* out) const override;
  Diagnostics diagnostics() const override;

  const std::vector<std::unique_ptr<Disturbance>>& parts() const { return parts_; }

 private:
  std::vector<std::unique_ptr<Disturbance>> parts_;
  std::vector<std::size_t> signal_counts_;
};

}  // namespace usv
USVTRACK_API_END
