sg_add_test(test_geometry
  SOURCES
    test_mesh_shape.cpp
    test_mesh_repair.cpp
    test_hole_filling.cpp
    test_sampling.cpp
    test_sphere_union_volume.cpp
    test_real_meshes.cpp
    test_triangle_queries.cpp
  LIBS sphereguard::geometry Threads::Threads)
