# Per-target warnings and sanitizers: applied with hstdyn_set_options(target).
function(hstdyn_set_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                           -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 warns falsely on std::string concatenation at -O2 (GCC bug 105329), and where <string>
      # comes precompiled, on the same inlined copies as overflows (GCC bug 105651).
      target_compile_options(${target} PRIVATE -Wno-restrict)
      if(HSTDYN_PCH)
        target_compile_options(${target} PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
      endif()
    endif()
    if(HSTDYN_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
    if(HSTDYN_SANITIZE)
      # Every report stops the program, so that no test or fuzz run passes with one in its log.
      target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                             -fno-sanitize-recover=all)
      target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    endif()
  endif()
endfunction()

# The headers most of a target's files include, parsed once per target instead of once per file
# (HSTDYN_PCH): a header that needs one of them still includes it itself, and the installed package's
# consumer (tests/consumer) is built without, so a missing include still fails there.
set(HSTDYN_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
                       <span> <sstream> <stdexcept> <string> <string_view> <vector> <Eigen/Core>)
# `kind`: library (the engine's), library-layer (the others), command or tests. The tests share one, made by a target of its own with their
# flags (hstdyn_test_pch, tests/CMakeLists.txt), so that building one test builds no other.
function(hstdyn_precompile target kind)
  if(NOT HSTDYN_PCH)
    return()
  endif()
  if(kind STREQUAL "tests")
    target_precompile_headers(${target} REUSE_FROM hstdyn_test_pch)
  elseif(kind STREQUAL "test-headers")
    target_precompile_headers(${target} PRIVATE ${HSTDYN_PCH_HEADERS} <gtest/gtest.h>)
  elseif(kind STREQUAL "command")
    target_precompile_headers(${target} PRIVATE ${HSTDYN_PCH_HEADERS} <nlohmann/json.hpp>)
  elseif(kind STREQUAL "library-layer")  # the library's layers above the engine share its headers
    target_precompile_headers(${target} REUSE_FROM hstdyn_physics)
  else()
    target_precompile_headers(${target} PRIVATE ${HSTDYN_PCH_HEADERS})
  endif()
endfunction()
