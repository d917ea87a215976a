#pragma once
// A written-down emulation of how cuRobo loads a robot config (robot_cfg.kinematics), for
// v0.7 (CudaRobotGeneratorConfig, cuda_robot_generator.py) and v2 (KinematicsLoaderCfg,
// curobo/_src/robot/loader/). Read from cuRobo's source (v0.7.8 and main, 2026-06): each
// rule names the loader's failure it stands for. Test-only: yaml-cpp and urdfdom.
#include <string>
#include <vector>

namespace sg::test {

enum class CuroboLoader { V07, V2 };

// The errors cuRobo would raise loading this YAML text (empty: it loads). Paths in the file
// are resolved as cuRobo resolves them: absolute, or under its own assets folder (which
// this emulation treats as an error, since no such folder holds the user's robot).
std::vector<std::string> curoboLoadErrors(const std::string& yaml_text, CuroboLoader loader);

}  // namespace sg::test
