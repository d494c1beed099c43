#pragma once
// The short-crested irregular sea of section 3 as a disturbance: a realization made once
// (from a seed, or read from a wave file), evaluated by the fast kernel at every call.
#include <memory>
#include <string>

#include "usvtrack/core/api.hpp"
#include "usvtrack/core/disturbance.hpp"
#include "usvtrack/core/parameters.hpp"
#include "usvtrack/models/waves/wave_kernel.hpp"
#include "usvtrack/models/waves/wave_parameters.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

struct WaveModelSettings {
  RealizationSettings realization;
  std::string file;  // when non-empty, the realization is read from this wave file instead
  VesselDimensions dimensions;
  WavePhase phase = WavePhase::encounter;
  WaveLoadParts loads = WaveLoadParts::both;
  double skip_tolerance = 0.0;
  KernelPrecision precision = KernelPrecision::double_precision;
};

// The model's settings of the [waves] keys (wave_parameters.hpp): the angles in radians.
WaveModelSettings wave_settings(const WaveParameters& p);
// Those of the [waves] keys of checked values (view: "waves.").
WaveModelSettings wave_settings_from(const ParameterView& view);
// Builds (or reads) the realization the settings describe.
WaveRealization realization_for(const WaveModelSettings& settings);
// A short text of the settings, for the comment lines of an exported file.
std::string describe(const WaveModelSettings& settings);

class WaveDisturbance final : public Disturbance {
 public:
  WaveDisturbance(const WaveRealization& realization, const WaveModelSettings& settings);
  Vec3 force(double t, const Vec3& eta, const Vec3& nu) const override;
  // first_order_X/Y/N and drift_X/Y/N (N, N, N m), as selected by the loads setting.
  std::vector<std::string> signal_names() const override;
  void signals(double t, const Vec3& eta, const Vec3& nu, double* out) const override;
  // On the host: wave_kernel_instruction_set, the kernel's variant (avx512f, avx2, x86-64), which
  // can move the last bits of the loads. Of the realisation: wave_kernel_precision (double,
  // single), wave_components and wave_active_components (those kept under waves.skip_tolerance).
  Diagnostics diagnostics() const override;

  WaveLoads loads(double t, const Vec3& eta, const Vec3& nu) const;  // parts zeroed as selected
  const WaveRealization& realization() const { return realization_; }
  const WaveKernel& kernel() const { return kernel_; }

 private:
  WaveRealization realization_;
  WaveModelSettings settings_;
  WaveKernel kernel_;
};

}  // namespace usv::waves
USVTRACK_API_END
