add_library(sphereguard_sim placeholder.cpp)
add_library(sphereguard::sim ALIAS sphereguard_sim)
target_link_libraries(sphereguard_sim PUBLIC sphereguard::runtime sphereguard::robot)
target_include_directories(sphereguard_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sphereguard>)
set_target_properties(sphereguard_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME sphereguard_sim)
