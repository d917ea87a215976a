# The control-point YAML: schema, strict reader, exact writer, source hash, and the
# formats other tools read (cuRobo spheres, spherized URDF). Part of the installed runtime,
# so it uses only kinematics, common, Eigen and yaml-cpp.
add_library(sphereguard_config
  control_model.cpp
  number_text.cpp
  rpy.cpp
  yaml_text.cpp
  strict_yaml.cpp
  controller_parameters_yaml.cpp
  control_yaml_reader.cpp
  control_yaml_writer.cpp
  source_hash.cpp
  link_spheres.cpp
  curobo_spheres.cpp
  xrdf.cpp
  xml_text.cpp
  spherized_urdf.cpp
  srdf.cpp)
add_library(sphereguard::config ALIAS sphereguard_config)
target_link_libraries(sphereguard_config PUBLIC sphereguard::kinematics sphereguard::common yaml-cpp)
target_include_directories(sphereguard_config PUBLIC
  $<BUILD_INTERFACE:${SG_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(sphereguard_config PROPERTIES EXPORT_NAME config OUTPUT_NAME sphereguard_config)
