# Triangle meshes: repair, inside tests, distances, sampling (CGAL, only inside the .cpp files).
find_package(CGAL REQUIRED)
add_library(sphereguard_geometry
  triangle_mesh.cpp
  mesh_repair.cpp
  hole_filling.cpp
  triangle_queries.cpp
  mesh_shape.cpp
  sphere_union_volume.cpp)
add_library(sphereguard::geometry ALIAS sphereguard_geometry)
target_link_libraries(sphereguard_geometry PUBLIC sphereguard::common Eigen3::Eigen
  PRIVATE CGAL::CGAL Threads::Threads)
target_include_directories(sphereguard_geometry PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
set_target_properties(sphereguard_geometry PROPERTIES EXPORT_NAME geometry OUTPUT_NAME sphereguard_geometry)
