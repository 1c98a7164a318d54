include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The engine and its files (hstdyn::hstdyn); the sweep layer is the command's until a package needs it.
install(TARGETS hstdyn hstdyn_physics hstdyn_io EXPORT hstdynTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hstdyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN sweep EXCLUDE)
install(EXPORT hstdynTargets NAMESPACE hstdyn:: FILE hstdynTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hstdyn)
configure_package_config_file(cmake/hstdynConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/hstdynConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hstdyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hstdynConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hstdynConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hstdynConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hstdyn)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hstdyn)
if(HSTDYN_BUILD_APPS)
  install(TARGETS hstdyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
