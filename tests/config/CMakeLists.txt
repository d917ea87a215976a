sg_add_test(test_config
  SOURCES
    test_sha256.cpp
    test_control_yaml_malformed.cpp
    test_control_yaml_roundtrip.cpp
    test_controller_parameters_yaml.cpp
    test_source_hash.cpp
    test_curobo_spheres.cpp
    test_srdf.cpp
  LIBS sphereguard::config)

# urdfdom only as the independent parser the spherized URDF must satisfy (test-only).
find_package(urdfdom REQUIRED)
sg_add_test(test_config_spherized_urdf
  SOURCES test_spherized_urdf.cpp
  LIBS sphereguard::config urdfdom::urdfdom_model)
