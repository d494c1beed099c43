#include "usvtrack/studies/records/control_effort.hpp"

#include <cmath>
#include <complex>
#include <numeric>
#include <utility>

namespace usv {

std::vector<double> power_spectrum(std::vector<double> x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> a(x.begin(), x.end());
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversed order
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double angle = -2.0 * 3.14159265358979323846 / static_cast<double>(len);
    for (std::size_t start = 0; start < n; start += len)
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> w = std::polar(1.0, angle * static_cast<double>(k));
        const std::complex<double> u = a[start + k], v = a[start + k + len / 2] * w;
        a[start + k] = u + v;
        a[start + k + len / 2] = u - v;
      }
  }
  std::vector<double> p(n / 2 + 1);
  for (std::size_t j = 0; j < p.size(); ++j) p[j] = std::norm(a[j]);
  return p;
}

ControlEffortMeter::ControlEffortMeter(double interval, double cutoff) : interval_(interval), cutoff_(cutoff) {
  for (auto& s : segment_) s.reserve(segment_samples);
}

void ControlEffortMeter::add(const Vec3& tau) {
  if (count_ > 0) variation_ += (tau - previous_).cwiseAbs();
  previous_ = tau;
  ++count_;
  for (int i = 0; i < 3; ++i) segment_[i].push_back(tau[i]);
  if (segment_[0].size() == segment_samples) flush();
}

void ControlEffortMeter::flush() {
  const std::size_t m = segment_[0].size();
  if (m < 2) {
    for (auto& s : segment_) s.clear();
    return;
  }
  std::size_t n = 1;
  while (n < m) n <<= 1;
  for (int i = 0; i < 3; ++i) {
    std::vector<double>& s = segment_[i];
    const double mean = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(m);
    std::vector<double> x(n, 0.0);
    for (std::size_t k = 0; k < m; ++k) x[k] = s[k] - mean;
    const std::vector<double> p = power_spectrum(std::move(x));
    // One-sided: bins 1 .. n/2 - 1 stand for two frequencies each, 0 and n/2 for one.
    for (std::size_t j = 1; j < p.size(); ++j) {
      const double weight = j == n / 2 ? 1.0 : 2.0;
      const double frequency = static_cast<double>(j) / (static_cast<double>(n) * interval_);
      total_[i] += weight * p[j];
      if (frequency > cutoff_) above_[i] += weight * p[j];
    }
    s.clear();
  }
}

std::array<std::optional<double>, 3> ControlEffortMeter::high_frequency_fraction() {
  if (!flushed_) {
    flush();
    flushed_ = true;
  }
  std::array<std::optional<double>, 3> f;
  if (count_ < 8 || !(interval_ > 0.0) || cutoff_ >= 0.5 / interval_) return f;
  for (int i = 0; i < 3; ++i)
    if (total_[i] > 0.0) f[i] = above_[i] / total_[i];
  return f;
}

}  // namespace usv
