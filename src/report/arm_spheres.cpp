#include "sphereguard/report/arm_spheres.h"

#include <algorithm>

namespace sg::report {

ArmSpheres placeSpheres(const config::ArmModel& arm, const Eigen::VectorXd& q) {
  ArmSpheres out;
  kin::ChainPose pose(arm.chain.dof());
  if (q.size() == arm.chain.dof()) arm.chain.forward(q, pose);
  for (const auto& s : arm.spheres) {
    const int frame = std::clamp(s.frame, 0, arm.chain.dof());
    out.centers.push_back(pose.frames[frame] * s.center);
    out.radii.push_back(s.radius);
    out.margins.push_back(s.margin);
    out.links.push_back(s.link);
  }
  return out;
}

std::map<std::string, double> armJointValues(const config::ControlModel& model, const std::array<Eigen::VectorXd, 2>& q) {
  std::map<std::string, double> joints;
  for (size_t arm = 0; arm < 2 && arm < model.arms.size(); ++arm) {
    const auto& chain_joints = model.arms[arm].chain.joints();
    for (size_t j = 0; j < chain_joints.size() && static_cast<Eigen::Index>(j) < q[arm].size(); ++j)
      joints[chain_joints[j].name] = q[arm][static_cast<Eigen::Index>(j)];
  }
  return joints;
}

std::set<std::pair<std::string, std::string>> ignoredLinkPairs(const config::ControlModel& model) {
  std::set<std::pair<std::string, std::string>> ignored;
  for (const auto& p : model.ignored_pairs) {
    ignored.insert({p.link_a, p.link_b});
    ignored.insert({p.link_b, p.link_a});
  }
  return ignored;
}

SpherePair closestSpherePair(const ArmSpheres& first, const ArmSpheres& second,
                             const std::set<std::pair<std::string, std::string>>& ignored) {
  SpherePair best;
  for (size_t i = 0; i < first.centers.size(); ++i)
    for (size_t j = 0; j < second.centers.size(); ++j) {
      if (ignored.count({first.links[i], second.links[j]})) continue;
      const double m = std::max(first.margins[i] + second.margins[j], 1e-9);
      const double beta = ((first.centers[i] - second.centers[j]).norm() - first.radii[i] - second.radii[j]) / m;
      if (beta < best.beta) best = {static_cast<int>(i), static_cast<int>(j), beta};
    }
  return best;
}

}  // namespace sg::report
