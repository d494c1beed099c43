#pragma once
// The signals through which a controller says what its anti-windup did (controllers/anti_windup.hpp,
// docs/PLUGINS.md): at each evaluation, the largest change the scheme made to the rate of one of
// the law's states, |x_dot_j as applied - f_j as written| in that state's unit per second (0 while
// it changed nothing). For each of these a law writes, a run's summary reports the fraction of the
// output samples at which the scheme acted and the largest change it made, so a scheme that makes
// a law worse shows how much it intervened. Any law, built in or a plugin, that names a signal so
// gets both.
namespace usv::windup_signal {

inline constexpr const char* integral = "anti_windup_correction";      // an integral state (eq. 57's, a PID's)
inline constexpr const char* estimate = "estimate_freeze_correction";  // an adaptive estimate, frozen while saturated

}  // namespace usv::windup_signal
