add_library(sphereguard_robot placeholder.cpp)
add_library(sphereguard::robot ALIAS sphereguard_robot)
target_link_libraries(sphereguard_robot PUBLIC sphereguard::kinematics sphereguard::common)
target_include_directories(sphereguard_robot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_robot PROPERTIES EXPORT_NAME robot OUTPUT_NAME sphereguard_robot)
