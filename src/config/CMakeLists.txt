add_library(sphereguard_config placeholder.cpp)
add_library(sphereguard::config ALIAS sphereguard_config)
target_link_libraries(sphereguard_config PUBLIC sphereguard::kinematics sphereguard::common yaml-cpp)
target_include_directories(sphereguard_config PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_config PROPERTIES EXPORT_NAME config OUTPUT_NAME sphereguard_config)
