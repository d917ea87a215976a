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
# Only what a robot controller includes: the runtime's API, the chain, the control-point model
# and its reader, the error type, and the headers those include (tests/runtime's consumer test
# compiles each installed header on its own, so a missing one fails there). The tool-side
# headers (the control document's metadata, the other tools' formats, the strict YAML helpers,
# hashing, the parallel loop) stay in the build tree. cmake/docs.cmake documents these.
set(SG_PUBLIC_HEADERS
  common/error.h
  kinematics/chain.h
  config/sphere.h
  config/control_model.h
  config/control_yaml.h
  runtime/runtime_types.h
  runtime/controller_io.h
  runtime/formulas.h
  runtime/guard.h
  runtime/controller_model.h
  runtime/workspace.h
  runtime/controller.h)
foreach(header ${SG_PUBLIC_HEADERS})
  get_filename_component(_sg_header_dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphereguard/${_sg_header_dir}
    COMPONENT runtime)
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
