# Robot layer: URDF parsing, mesh loading, primitives, topology, configs, real robots.
sg_add_test(test_robot_urdf SOURCES urdf_parsing_test.cpp arm_naming_test.cpp LIBS sphereguard::robot)
sg_add_test(test_robot_meshes SOURCES primitive_mesh_test.cpp mesh_loader_test.cpp LIBS sphereguard::robot)
sg_add_test(test_robot_config SOURCES robot_config_test.cpp LIBS sphereguard::robot)
sg_add_test(test_robot_real SOURCES real_robots_test.cpp LIBS sphereguard::robot)
