add_library(sphereguard_runtime placeholder.cpp)
add_library(sphereguard::runtime ALIAS sphereguard_runtime)
target_link_libraries(sphereguard_runtime PUBLIC sphereguard::kinematics sphereguard::config)
target_include_directories(sphereguard_runtime PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME sphereguard_runtime)
