# Builds the control model (DESIGN.md section 3): spheres onto the arms' chain frames, the
# ignored pairs by sampling, where a robot and its config come from (flags or what a spheres
# file records), and the cuRobo robot config, XRDF and MoveIt disabled pairs of a built model.
add_library(sphereguard_model
  control_model_builder.cpp
  robot_source.cpp
  curobo_export.cpp
  moveit_pairs.cpp)
add_library(sphereguard::model ALIAS sphereguard_model)
target_link_libraries(sphereguard_model PUBLIC sphereguard::fit sphereguard::robot sphereguard::config
  sphereguard::common PRIVATE yaml-cpp)
target_include_directories(sphereguard_model PUBLIC $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
