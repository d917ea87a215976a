#pragma once
// The arms every kinematics test runs on: the three real robots with the arms of their
// shipped configs (tool frames included) and the demo robot with its proposed arms.
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"
#include "support/test_support.h"

namespace sg::test {

struct ArmCase {
  std::string robot;
  std::filesystem::path urdf;
  robot::ArmSpec arm;
};

// Cases whose files exist; `skipped` collects the reasons for the rest.
inline std::vector<ArmCase> armCases(std::vector<std::string>& skipped) {
  std::vector<ArmCase> cases;
  const auto robots = robotsDir();
  const std::pair<const char*, const char*> real[] = {{"panda", "panda/franka_panda.urdf"},
                                                      {"baxter", "baxter/baxter_description/urdf/baxter.urdf"},
                                                      {"dual_ur10e", "dual_ur10e/dual_ur10e.urdf"}};
  for (const auto& [name, relative] : real) {
    if (!robots || !std::filesystem::exists(*robots / relative)) {
      skipped.push_back(std::string(name) + ": SPHEREGUARD_ROBOTS/" + relative + " not found");
      continue;
    }
    const auto config = robot::loadRobotConfig(sourceDir() / "configs" / (std::string(name) + ".yaml"));
    for (const auto& arm : config.arms) cases.push_back({name, *robots / relative, arm});
  }
  if (std::filesystem::exists(demoUrdf())) {
    robot::LoadOptions options;
    options.load_meshes = false;
    const auto model = robot::RobotModel::load(demoUrdf(), options);
    int i = 0;
    for (const auto& p : model.proposeArms()) cases.push_back({"demo", demoUrdf(), {"arm" + std::to_string(++i), p.base_link, p.tip_link, ""}});
  } else {
    skipped.push_back("demo robot: " + demoUrdf().string() + " does not exist yet (sphereguard make-demo-robot writes it)");
  }
  return cases;
}

// A configuration within the joint limits (continuous joints: one turn either way).
inline Eigen::VectorXd randomConfiguration(const kin::Chain& chain, std::mt19937& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    const auto& j = chain.joints()[static_cast<size_t>(k)];
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

}  // namespace sg::test
