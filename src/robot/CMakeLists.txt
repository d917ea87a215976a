# URDF (urdfdom) and meshes (assimp) → kinematic tree, link geometry, arm chains.
# urdfdom, tinyxml2 and assimp stay private: no header of this folder includes them.
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(console_bridge REQUIRED)
add_library(sphereguard_robot
  mesh.cpp
  mesh_topology.cpp
  mesh_loader.cpp
  primitive_mesh.cpp
  package_resolver.cpp
  urdf_reader.cpp
  robot_model.cpp
  tree_kinematics.cpp
  robot_config.cpp
  robot_inspection.cpp
  arm_naming.cpp
  demo_robot.cpp)
add_library(sphereguard::robot ALIAS sphereguard_robot)
target_link_libraries(sphereguard_robot PUBLIC sphereguard::kinematics sphereguard::config sphereguard::common
  PRIVATE urdfdom::urdfdom_model assimp::assimp yaml-cpp tinyxml2::tinyxml2 ${console_bridge_LIBRARIES})
target_include_directories(sphereguard_robot PUBLIC $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
target_include_directories(sphereguard_robot PRIVATE ${urdfdom_INCLUDE_DIRS} ${console_bridge_INCLUDE_DIRS})
