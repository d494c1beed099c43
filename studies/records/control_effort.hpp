#pragma once
// Chattering and control effort of a run from tau on its output grid: the total variation
// sum |tau_i(t_k+1) - tau_i(t_k)| and the fraction of tau_i's power above a stated frequency.
// The power spectrum is Welch's averaged periodogram without overlap or window: segments of
// segment_samples consecutive samples (the last one may be shorter), each with its mean removed
// and zero-padded to a power of two, their squared DFT magnitudes summed per frequency; the
// fraction is the part of that sum at frequencies above the cutoff (Parseval: of the variance
// about each segment's mean). Memory is one segment, whatever the length of the run.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "usvtrack/core/types.hpp"

namespace usv {

class ControlEffortMeter {
 public:
  static constexpr std::size_t segment_samples = 4096;
  // interval: the spacing of the samples (s); cutoff: the frequency above which power counts (Hz).
  ControlEffortMeter(double interval, double cutoff);

  void add(const Vec3& tau);

  const Vec3& total_variation() const { return variation_; }
  // The fraction of the power above the cutoff per DOF; empty when no segment had variance, when
  // fewer than 8 samples were given, or when the cutoff is at or above the Nyquist frequency
  // 1 / (2 interval) (no frequency of the grid is above it).
  std::array<std::optional<double>, 3> high_frequency_fraction();

 private:
  void flush();

  double interval_, cutoff_;
  std::size_t count_ = 0;
  Vec3 variation_ = Vec3::Zero(), previous_ = Vec3::Zero();
  std::array<std::vector<double>, 3> segment_;
  Vec3 above_ = Vec3::Zero(), total_ = Vec3::Zero();
  bool flushed_ = false;
};

// The squared magnitudes |X_j|^2, j = 0 .. n/2, of the DFT of x (its size a power of two), by an
// iterative radix-2 FFT.
std::vector<double> power_spectrum(std::vector<double> x);

}  // namespace usv
