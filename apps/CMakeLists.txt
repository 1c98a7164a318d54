add_executable(hstdyn_cli hstdyn.cpp comfort_command.cpp contact_command.cpp sweep_command.cpp)
set_target_properties(hstdyn_cli PROPERTIES OUTPUT_NAME hstdyn)
hstdyn_set_options(hstdyn_cli)
hstdyn_precompile(hstdyn_cli command)
target_link_libraries(hstdyn_cli PRIVATE hstdyn_sweep CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(hstdyn_cli PRIVATE HSTDYN_VERSION="${PROJECT_VERSION}")

# `hstdyn contact` draws its plots with scripts/plot_contact.py when a Python 3 with numpy and
# matplotlib is found (Debian's python3-numpy and python3-matplotlib).
include(${PROJECT_SOURCE_DIR}/cmake/HstdynPython.cmake)
hstdyn_find_python(HSTDYN_PLOT_PYTHON "numpy, matplotlib" "Python 3 with numpy and matplotlib, for hstdyn contact's plots")
if(HSTDYN_PLOT_PYTHON)
  target_compile_definitions(hstdyn_cli PRIVATE HSTDYN_PLOT_PYTHON="${HSTDYN_PLOT_PYTHON}"
                             HSTDYN_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_contact.py")
else()
  message(STATUS "No Python 3 with numpy and matplotlib: hstdyn contact writes no plots")
endif()
