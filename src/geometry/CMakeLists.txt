add_library(sphereguard_geometry placeholder.cpp)
add_library(sphereguard::geometry ALIAS sphereguard_geometry)
target_link_libraries(sphereguard_geometry PUBLIC sphereguard::common)
target_include_directories(sphereguard_geometry PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_geometry PROPERTIES EXPORT_NAME geometry OUTPUT_NAME sphereguard_geometry)
