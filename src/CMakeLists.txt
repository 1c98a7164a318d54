# The library in its layers, each a target that links only the ones below it (docs/architecture.md;
# tests/layers_test.py fails when a file includes a header of a layer above its own):
#   hstdyn_physics  src/{core,solver,track,contact,forces,bearing,model,sim,analysis}: the engine,
#                   Eigen and SUNDIALS only: it reads and writes no file;
#   hstdyn_io       src/io: scenarios, vehicles, profiles and sweeps read, summaries and time series
#                   written (yaml-cpp, nlohmann-json, OpenSSL);
#   hstdyn_sweep    src/sweep: output directories written safely, sweeps planned, run, merged and
#                   exported (HDF5); built with the command, which is the layer above (apps/).
# Every .cpp of a layer's folders belongs to it; a new file needs no edit here.
set(HSTDYN_PHYSICS_DIRS core solver track contact forces bearing model sim analysis)
set(_physics_sources)
foreach(dir IN LISTS HSTDYN_PHYSICS_DIRS)
  file(GLOB_RECURSE _dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(APPEND _physics_sources ${_dir_sources})
endforeach()
file(GLOB_RECURSE _io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
file(GLOB_RECURSE _sweep_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)

function(hstdyn_layer target)
  hstdyn_set_options(${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Private headers of the library (src/io/input_file.hpp, ...), included as "io/...".
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_library(hstdyn_physics STATIC ${_physics_sources})
hstdyn_layer(hstdyn_physics)
hstdyn_precompile(hstdyn_physics library)
target_link_libraries(hstdyn_physics
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)

add_library(hstdyn_io STATIC ${_io_sources})
hstdyn_layer(hstdyn_io)
hstdyn_precompile(hstdyn_io library-layer)
target_link_libraries(hstdyn_io PUBLIC hstdyn_physics PRIVATE yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)

# The library as the package gives it: the engine and its files.
add_library(hstdyn INTERFACE)
add_library(hstdyn::hstdyn ALIAS hstdyn)
target_link_libraries(hstdyn INTERFACE hstdyn_physics hstdyn_io)

if(HSTDYN_BUILD_APPS)
  add_library(hstdyn_sweep STATIC ${_sweep_sources})
  hstdyn_layer(hstdyn_sweep)
  hstdyn_precompile(hstdyn_sweep library-layer)
  target_link_libraries(hstdyn_sweep PUBLIC hstdyn_io PRIVATE nlohmann_json::nlohmann_json Threads::Threads hdf5::hdf5)
  target_compile_definitions(hstdyn_sweep PRIVATE HSTDYN_VERSION="${PROJECT_VERSION}")  # written into data sets
endif()

# The vector kernels run once per step for each of CVODE's vector operations: let the compiler
# vectorise them (their loops are element-wise, so exact aliasing of input and output is safe), and
# keep a*x + b*y unfused so that every clone of a kernel gives the same bits.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solver/serial_vector_ops.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
# Which SUNDIALS the library is built with, reported by `hstdyn info` and summary.json.
set(_sundials_build HSTDYN_SUNDIALS_VERSION="${SUNDIALS_VERSION}"
                    HSTDYN_SUNDIALS_BUILD="${HSTDYN_SUNDIALS_BUILD}")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solver/sundials_build.cpp PROPERTIES
                            COMPILE_DEFINITIONS "${_sundials_build}")
