# Installs the sphereguard executable and the runtime library as a CMake package, so that a
# user's controller does find_package(sphereguard) and links sphereguard::runtime.
include(CMakePackageConfigHelpers)

set(_sg_runtime_targets sphereguard_common sphereguard_kinematics sphereguard_config sphereguard_runtime)
install(TARGETS ${_sg_runtime_targets} EXPORT sphereguardTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir common kinematics config runtime)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphereguard
    FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT sphereguardTargets NAMESPACE sphereguard:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphereguard)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sphereguardConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sphereguardConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphereguard)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphereguardConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphereguardConfig.cmake ${PROJECT_BINARY_DIR}/sphereguardConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sphereguard)
if(TARGET sphereguard)
  install(TARGETS sphereguard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
