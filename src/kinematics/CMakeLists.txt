# Serial chains: forward kinematics and Jacobians (Eigen only; used by the runtime).
add_library(sphereguard_kinematics chain.cpp)
add_library(sphereguard::kinematics ALIAS sphereguard_kinematics)
target_link_libraries(sphereguard_kinematics PUBLIC Eigen3::Eigen)
target_include_directories(sphereguard_kinematics PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sphereguard_kinematics PROPERTIES EXPORT_NAME kinematics OUTPUT_NAME sphereguard_kinematics)
# The per-tick code: fully optimized whatever the build type's level (the controller runs in
# a user's real-time loop), and sqrt without errno (never read; the check costs a branch).
if(CMAKE_BUILD_TYPE MATCHES "Rel")
  target_compile_options(sphereguard_kinematics PRIVATE -O3 -fno-math-errno)
endif()
