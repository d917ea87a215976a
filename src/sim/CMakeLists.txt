# Kinematic simulation of both arms, scenarios, the APF baseline and the mesh ground truth
# (FCL, only inside mesh_ground_truth.cpp). FCL is taken through its CMake target, not
# pkg-config, whose flags would force -std=c++11.
find_package(fcl REQUIRED)
find_package(nlohmann_json REQUIRED)
# The tuner's derivative-free search: NLopt's C API, only inside tuner.cpp (SG_NLOPT_TARGET:
# the top-level CMakeLists.txt).
add_library(sphereguard_sim
  trace.cpp
  mesh_ground_truth.cpp
  sphere_gap.cpp
  planner.cpp
  baseline_controllers.cpp
  runtime_controller.cpp
  sim_controller.cpp
  simulation_config.cpp
  scenario.cpp
  home_search.cpp
  joint_sampling.cpp
  metrics.cpp
  simulator.cpp
  validation.cpp
  conservativeness_audit.cpp
  coarse_sphere_model.cpp
  sim_setup.cpp
  config_section_reader.cpp
  tuning_config.cpp
  tuner.cpp
  home_check.cpp
  sequential_check.cpp
  robot_config_draft.cpp
  tuning_plan.cpp)
add_library(sphereguard::sim ALIAS sphereguard_sim)
target_link_libraries(sphereguard_sim PUBLIC sphereguard::runtime sphereguard::model sphereguard::robot sphereguard::config
  sphereguard::kinematics sphereguard::common sphereguard::parallel Threads::Threads
  PRIVATE fcl yaml-cpp nlohmann_json::nlohmann_json ${SG_NLOPT_TARGET})
target_include_directories(sphereguard_sim PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>)
set_target_properties(sphereguard_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME sphereguard_sim)
