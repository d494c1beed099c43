#pragma once
// White Gaussian measurement noise as a pure function of (seed, sample index, component): the
// k-th sample's noise is the same however often, and in whatever order, it is asked for, so no
// generator state has to live anywhere (a const loop evaluates it at its events) and a run is
// reproduced from its seed on every machine. SplitMix64 (Steele, Lea, Flood 2014) hashes the
// three numbers to two uniforms, Box-Muller turns them into a standard normal.
#include <cmath>
#include <cstdint>

#include "usvtrack/core/api.hpp"

USVTRACK_API_BEGIN
namespace usv {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A standard normal number for sample k, component c (0..5: eta then nu) of the stream seed.
inline double standard_normal_sample(std::uint64_t seed, std::uint64_t k, unsigned c) {
  const std::uint64_t base = splitmix64(splitmix64(seed) ^ (k * 16 + c));
  const std::uint64_t a = splitmix64(base), b = splitmix64(base ^ 0x5851f42d4c957f2dULL);
  // 53-bit uniforms; u1 in (0, 1] so that its logarithm is finite.
  const double u1 = (static_cast<double>(a >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace usv
USVTRACK_API_END
