#pragma once
// A wave realization as a CSV file, so that the same sea can be rerun or fed to another
// implementation. Lines starting with '#' are comments; then the header
//   i,j,omega,theta,amplitude,phase
// and one row per component: band index, direction index, omega [rad/s], theta [rad, in
// [0, 2 pi)], amplitude zeta_A [m], phase eps [rad, in [0, 2 pi)]. Numbers are written in
// the shortest form that reads back to the same double, so export then import is exact.
#include <string>

#include "usvtrack/core/api.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

// comment: free text written as '#' lines at the top (settings, seed). Written through a
// temporary file and a rename, so a reader never sees half a file. Throws ConfigError when
// the file cannot be written.
void write_wave_file(const std::string& path, const WaveRealization& realization, const std::string& comment = "");

// Throws ConfigError naming the file, line and column of the first problem (missing or wrong
// header, wrong number of cells, a cell that is not a number, NaN or infinity, a value out of
// range, no components).
WaveRealization read_wave_file(const std::string& path);
// The same for the contents of a file; path names it in the messages.
WaveRealization parse_wave_file(const std::string& text, const std::string& path);

}  // namespace usv::waves
USVTRACK_API_END
