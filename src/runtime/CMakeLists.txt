# The runtime controller (DESIGN.md 2.3-2.6a): Eigen, the kinematics and the control-point
# model only, so that it installs without CGAL/OpenCV/NLopt/assimp/urdfdom/FCL.
add_library(sphereguard_runtime
  controller.cpp
  controller_model.cpp
  controller_model_yaml.cpp
  formulas.cpp
  guard.cpp
  joint_limits.cpp
  pair_scan.cpp
  segment_distance.cpp
  workspace.cpp
  yielding.cpp)
add_library(sphereguard::runtime ALIAS sphereguard_runtime)
target_link_libraries(sphereguard_runtime PUBLIC sphereguard::kinematics sphereguard::config sphereguard::common
  Eigen3::Eigen)
target_include_directories(sphereguard_runtime PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sphereguard_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME sphereguard_runtime)
# The per-tick code: fully optimized whatever the build type's level (the controller runs in
# a user's real-time loop), and sqrt without errno (never read; the check costs a branch).
if(CMAKE_BUILD_TYPE MATCHES "Rel")
  target_compile_options(sphereguard_runtime PRIVATE -O3 -fno-math-errno)
endif()
