#include "hstdyn/solver/sundials_build.hpp"

#include <string_view>

#include <sundials/sundials_config.h>

// Defined for this file alone by src/CMakeLists.txt from what cmake/HstdynSundials.cmake found, so
// that another SUNDIALS recompiles only this file.
#if !defined(HSTDYN_SUNDIALS_VERSION) || !defined(HSTDYN_SUNDIALS_BUILD)
#error "HSTDYN_SUNDIALS_VERSION and HSTDYN_SUNDIALS_BUILD must be defined by the build"
#endif
static_assert(std::string_view(HSTDYN_SUNDIALS_VERSION) == SUNDIALS_VERSION,
              "the SUNDIALS headers are not those of the package CMake found");

namespace hstdyn {

SundialsBuild sundials_build() { return {HSTDYN_SUNDIALS_VERSION, HSTDYN_SUNDIALS_BUILD}; }

}  // namespace hstdyn
