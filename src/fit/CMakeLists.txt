# Sphere fitting: cylinder model, NLopt optimization, certification, metrics (NLopt and
# yaml-cpp only inside the .cpp files).
find_package(NLopt REQUIRED CONFIG)
# Debian ships the C library (NLopt::nlopt) and the one built with its C++ algorithms
# (NLopt::nlopt_cxx); both export the C API used here.
if(TARGET NLopt::nlopt)
  set(SG_NLOPT_TARGET NLopt::nlopt)
else()
  set(SG_NLOPT_TARGET NLopt::nlopt_cxx)
endif()
add_library(sphereguard_fit
  coverage_samples.cpp
  cylinder_model.cpp
  link_fitter.cpp
  certification.cpp
  metrics.cpp
  mirror.cpp
  robot_fitter.cpp
  sphere_set_io.cpp)
add_library(sphereguard::fit ALIAS sphereguard_fit)
target_link_libraries(sphereguard_fit PUBLIC sphereguard::geometry sphereguard::robot sphereguard::common
  Eigen3::Eigen PRIVATE ${SG_NLOPT_TARGET} yaml-cpp Threads::Threads)
target_include_directories(sphereguard_fit PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_fit PROPERTIES EXPORT_NAME fit OUTPUT_NAME sphereguard_fit)
