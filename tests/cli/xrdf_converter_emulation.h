#pragma once
// A written-down emulation of cuRobo's XRDF converter, convert_xrdf_to_curobo
// (curobo/_src/util/xrdf_util.py on main, src/curobo/util/xrdf_utils.py in v0.7.8; the same
// logic in both), read from its source: each rule names the error it stands for. Its output
// is the robot config the converter hands to the loader, which curoboLoadErrors (the loader
// emulation) then checks. Test-only: yaml-cpp and urdfdom.
#include <string>
#include <utility>
#include <vector>

#include "curobo_loader_emulation.h"

namespace sg::test {

struct XrdfConversion {
  std::vector<std::string> errors;   // what the converter raises (empty: it converted)
  std::string robot_config;          // its output as robot_cfg.kinematics YAML, when converted
  // The c-space joints with the default position the converter gives each. It collects the
  // defaults in the URDF's joint order and pairs them with cspace.joint_names by position,
  // so a c-space in another order shifts them onto the wrong joints without an error.
  std::vector<std::pair<std::string, double>> active_defaults;
  std::vector<std::pair<std::string, double>> lock_joints;
};

// `file_name` is the XRDF's name (cuRobo takes a file as XRDF only by its extension);
// `urdf_path` the URDF given beside it.
XrdfConversion convertXrdfLikeCurobo(const std::string& xrdf_text, const std::string& file_name,
                                     const std::string& urdf_path, CuroboLoader loader);

}  // namespace sg::test
