# Sphere fitting: cylinder model, NLopt optimization, certification, metrics (NLopt and
# yaml-cpp only inside the .cpp files).
# SG_NLOPT_TARGET: the top-level CMakeLists.txt.
add_library(sphereguard_fit
  coverage_samples.cpp
  cylinder_model.cpp
  link_fitter.cpp
  certification.cpp
  congruence.cpp
  metrics.cpp
  mirror.cpp
  robot_fitter.cpp
  fit_plan.cpp
  joint_sweep.cpp
  sphere_set_io.cpp
  metrics_table.cpp)
add_library(sphereguard::fit ALIAS sphereguard_fit)
target_link_libraries(sphereguard_fit PUBLIC sphereguard::geometry sphereguard::robot sphereguard::common
  Eigen3::Eigen sphereguard::parallel PRIVATE ${SG_NLOPT_TARGET} yaml-cpp Threads::Threads)
target_include_directories(sphereguard_fit PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
set_target_properties(sphereguard_fit PROPERTIES EXPORT_NAME fit OUTPUT_NAME sphereguard_fit)
