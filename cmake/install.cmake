# Installs the sphereguard executable and the runtime library as a CMake package, so that a
# user's controller does find_package(sphereguard) and links sphereguard::runtime.
# Component "runtime": the four runtime libraries, their headers and the package files
# (needs only Eigen and yaml-cpp); component "cli": the sphereguard command. A plain
# `cmake --install build --prefix P` installs both.
include(CMakePackageConfigHelpers)

set(_sg_runtime_targets sphereguard_common sphereguard_kinematics sphereguard_config sphereguard_runtime)
set(_sg_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/sphereguard)
install(TARGETS ${_sg_runtime_targets} EXPORT sphereguardTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime)
foreach(dir common kinematics config runtime)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphereguard
    COMPONENT runtime FILES_MATCHING PATTERN "*.h" PATTERN "parallel_for.h" EXCLUDE)
endforeach()
install(EXPORT sphereguardTargets NAMESPACE sphereguard:: DESTINATION ${_sg_package_dir} COMPONENT runtime)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sphereguardConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sphereguardConfig.cmake INSTALL_DESTINATION ${_sg_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sphereguardConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sphereguardConfig.cmake ${PROJECT_BINARY_DIR}/sphereguardConfigVersion.cmake
  DESTINATION ${_sg_package_dir} COMPONENT runtime)
if(TARGET sphereguard)
  install(TARGETS sphereguard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()
