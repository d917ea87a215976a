add_library(sphereguard_fit placeholder.cpp)
add_library(sphereguard::fit ALIAS sphereguard_fit)
target_link_libraries(sphereguard_fit PUBLIC sphereguard::geometry sphereguard::robot)
target_include_directories(sphereguard_fit PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_fit PROPERTIES EXPORT_NAME fit OUTPUT_NAME sphereguard_fit)
