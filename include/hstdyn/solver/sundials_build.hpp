#pragma once
/// @file
/// The SUNDIALS hstdyn was built with, for `hstdyn info` and summary.json: a run's speed depends on
/// it (Debian 12's library is unoptimised), its results on its version.

namespace hstdyn {

struct SundialsBuild {
  const char* version;  ///< "6.4.1"
  const char* build;    ///< "debian-source-release", "system" or "user", as CMake found it
};
SundialsBuild sundials_build();

}  // namespace hstdyn
