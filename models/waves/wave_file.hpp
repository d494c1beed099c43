#pragma once
// A wave realization as a CSV file, so that the same sea can be rerun or fed to another
// implementation. Lines starting with '#' are comments; then the header
//   i,j,omega,theta,amplitude,phase
// and one row per component: band index, direction index, omega [rad/s], theta [rad, in
// [0, 2 pi)], amplitude zeta_A [m], phase eps [rad, in [0, 2 pi)]. Numbers are written in
// the shortest form that reads back to the same double, so export then import is exact.
#include <cstddef>
#include <string>

#include "usvtrack/core/api.hpp"
#include "usvtrack/models/waves/wave_realization.hpp"

USVTRACK_API_BEGIN
namespace usv::waves {

// The most bytes a row takes: two indices of up to 10 digits and four doubles of up to 24
// characters in their shortest form, with the commas and the line end.
inline constexpr std::size_t wave_file_row_max_bytes = 10 + 1 + 10 + 4 * (1 + 24) + 1;
// The most read from a wave file: the rows of the largest realization (max_wave_components) and
// a megabyte of comments (core/input_file.hpp).
inline constexpr std::size_t wave_file_max_bytes = max_wave_components * wave_file_row_max_bytes + 1'000'000;
// An upper bound of the size of the file write_wave_file writes, before it is made (output.max_bytes).
std::size_t wave_file_size_bound(std::size_t components, const std::string& comment);

// comment: free text written as '#' lines at the top (settings, seed). Written through a
// temporary file and a rename, so a reader never sees half a file. Throws ConfigError when
// the file cannot be written.
void write_wave_file(const std::string& path, const WaveRealization& realization, const std::string& comment = "");

// Throws ConfigError naming the file, line and column of the first problem (missing or wrong
// header, wrong number of cells, a cell that is not a number, NaN or infinity, a value out of
// range, no components, more than max_wave_components), or naming the file when it is not a
// regular file or a pipe, or holds more than wave_file_max_bytes.
WaveRealization read_wave_file(const std::string& path);
// The same for the contents of a file; path names it in the messages.
WaveRealization parse_wave_file(const std::string& text, const std::string& path);

}  // namespace usv::waves
USVTRACK_API_END
