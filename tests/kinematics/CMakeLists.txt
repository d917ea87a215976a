# Kinematics: our chains against KDL (the independent oracle) and against finite differences.
# KDL and kdl_parser are test-only dependencies: kdl_parser pulls part of ROS 1, so it is
# found here and never linked into src/.
sg_add_test(test_kinematics_point_jacobian SOURCES point_jacobian_test.cpp LIBS sphereguard::robot sphereguard::kinematics)

# kdl_parser's CMake config drags in ROS' urdf/pluginlib/ament configs (which need Python
# modules that a plain machine lacks), so find its library and header directly.
find_package(orocos_kdl QUIET)
find_library(SG_KDL_PARSER_LIBRARY kdl_parser)
find_path(SG_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
if(orocos_kdl_FOUND AND SG_KDL_PARSER_LIBRARY AND SG_KDL_PARSER_INCLUDE_DIR)
  sg_add_test(test_kinematics_kdl SOURCES kdl_comparison_test.cpp
    LIBS sphereguard::robot sphereguard::kinematics ${orocos_kdl_LIBRARIES} ${SG_KDL_PARSER_LIBRARY})
  target_include_directories(test_kinematics_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${SG_KDL_PARSER_INCLUDE_DIR})
else()
  message(WARNING "orocos_kdl / kdl_parser not found (Debian: liborocos-kdl-dev libkdl-parser-dev): "
                  "the KDL comparison test is not built")
endif()
