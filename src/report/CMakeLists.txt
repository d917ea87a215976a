add_library(sphereguard_report placeholder.cpp)
add_library(sphereguard::report ALIAS sphereguard_report)
target_link_libraries(sphereguard_report PUBLIC sphereguard::sim sphereguard::fit sphereguard::robot)
target_include_directories(sphereguard_report PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_report PROPERTIES EXPORT_NAME report OUTPUT_NAME sphereguard_report)
