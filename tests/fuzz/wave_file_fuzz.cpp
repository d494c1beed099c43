// Fuzzes the wave-file reader (waves.file). The only allowed outcomes are a realization whose
// every component is in range, or a ConfigError; anything else (another exception, a crash, a
// sanitizer report, an out-of-range component) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/types.hpp"
#include "usvtrack/models/waves/wave_file.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const usv::waves::WaveRealization r = usv::waves::parse_wave_file(text, "fuzz.csv");
    if (r.size() == 0) std::abort();  // "no components" must be an error
    for (std::size_t c = 0; c < r.size(); ++c) {
      const bool ok = r.band[c] >= 0 && r.direction[c] >= 0 && std::isfinite(r.omega[c]) && r.omega[c] >= 0.0 &&
                      r.theta[c] >= 0.0 && r.theta[c] < 2.0 * usv::pi && std::isfinite(r.amplitude[c]) &&
                      r.amplitude[c] >= 0.0 && r.phase[c] >= 0.0 && r.phase[c] < 2.0 * usv::pi;
      if (!ok) std::abort();
    }
    (void)usv::waves::realized_variance(r);
  } catch (const usv::ConfigError&) {
    // bad input, reported as such: the allowed outcome
  }
  return 0;
}
