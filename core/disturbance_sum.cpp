#include "usvtrack/core/disturbance_sum.hpp"

#include <set>
#include <stdexcept>

#include "usvtrack/core/errors.hpp"

namespace usv {

DisturbanceSum::DisturbanceSum(std::vector<std::unique_ptr<Disturbance>> parts) : parts_(std::move(parts)) {
  if (parts_.empty()) throw std::invalid_argument("DisturbanceSum: no part");
  std::set<std::string> names;
  for (const auto& part : parts_) {
    if (!part) throw std::invalid_argument("DisturbanceSum: a part is null");
    const auto part_names = part->signal_names();
    for (const auto& name : part_names)
      if (!names.insert(name).second)
        throw ConfigError("two parts of the run's disturbance (disturbance.type and the wind or the current) name the "
                          "time-series channel '" + name + "'; allowed: parts whose channels differ");
    signal_counts_.push_back(part_names.size());
  }
}

Vec3 DisturbanceSum::force(double t, const Vec3& eta, const Vec3& nu) const {
  Vec3 sum = parts_.front()->force(t, eta, nu);
  for (std::size_t i = 1; i < parts_.size(); ++i) sum += parts_[i]->force(t, eta, nu);
  return sum;
}

std::vector<std::string> DisturbanceSum::signal_names() const {
  std::vector<std::string> names;
  for (const auto& part : parts_)
    for (auto& name : part->signal_names()) names.push_back(std::move(name));
  return names;
}

void DisturbanceSum::signals(double t, const Vec3& eta, const Vec3& nu, double* out) const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    parts_[i]->signals(t, eta, nu, out);
    out += signal_counts_[i];
  }
}

Diagnostics DisturbanceSum::diagnostics() const {
  Diagnostics all;
  for (const auto& part : parts_)
    for (auto& d : part->diagnostics()) all.push_back(std::move(d));
  return all;
}

}  // namespace usv
