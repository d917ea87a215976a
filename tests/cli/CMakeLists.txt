# The demo robot (generator, committed files, geometry, limits) and the CLI end to end.
find_package(urdfdom REQUIRED)
sg_add_test(test_cli_demo_robot
  SOURCES test_demo_robot.cpp demo_robot_checks.cpp mesh_checks.cpp
  LIBS sphereguard::robot urdfdom::urdfdom_model yaml-cpp)
target_include_directories(test_cli_demo_robot PRIVATE ${urdfdom_INCLUDE_DIRS})

# Runs the built 'sphereguard' binary; building this test builds the command.
sg_add_test(test_cli_make_demo_robot SOURCES test_make_demo_robot_command.cpp LIBS sphereguard::common)
add_dependencies(test_cli_make_demo_robot sphereguard)

# export --format curobo and xrdf against the emulation of cuRobo's loaders and XRDF
# converter (runs the binary).
sg_add_test(test_cli_curobo_export
  SOURCES test_curobo_export.cpp curobo_loader_emulation.cpp xrdf_converter_emulation.cpp
  LIBS sphereguard::common urdfdom::urdfdom_model yaml-cpp)
target_include_directories(test_cli_curobo_export PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(test_cli_curobo_export PRIVATE SPHEREGUARD_CLI="$<TARGET_FILE:sphereguard>")
add_dependencies(test_cli_curobo_export sphereguard)
