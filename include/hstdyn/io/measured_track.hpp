#pragma once
/// @file
/// Reading a measured track irregularity from its CSV file (docs/track.md).

#include <filesystem>

#include "hstdyn/track/irregularity.hpp"

namespace hstdyn::track {

/// Reads a measured profile. CSV, header `distance_m,left_vertical_m,right_vertical_m` optionally
/// followed by `,left_lateral_m,right_lateral_m` (lateral zero when absent); distances in m,
/// strictly increasing and uniformly spaced (each step equal to the mean step within 1e-9 relative),
/// within ±1e7 m and spaced by at least 1e-6 m; irregularities within ±1 m; at least 2 rows. Blank
/// lines are ignored. Throws hstdyn::InputError naming the file and line for an unreadable or
/// over-64-MiB file, a wrong header, a wrong column count, a number that does not parse, is not
/// finite or is out of those bounds, or a bad distance.
Irregularity read_measured_csv(const std::filesystem::path& file);

}  // namespace hstdyn::track
