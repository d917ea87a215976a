#include "sphereguard/sim/joint_sampling.h"

#include <algorithm>
#include <cmath>

namespace sg::sim {

bool hasFiniteRange(const kin::ChainJoint& joint) {
  return joint.type != kin::JointType::Continuous && std::isfinite(joint.lower) && std::isfinite(joint.upper) &&
         joint.upper > joint.lower;
}

Eigen::VectorXd clampToLimits(const kin::Chain& chain, Eigen::VectorXd q) {
  for (int k = 0; k < chain.dof(); ++k) {
    const auto& joint = chain.joints()[static_cast<size_t>(k)];
    if (hasFiniteRange(joint)) q[k] = std::clamp(q[k], joint.lower, joint.upper);
  }
  return q;
}

Eigen::VectorXd middleOfRanges(const kin::Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    const auto& joint = chain.joints()[static_cast<size_t>(k)];
    q[k] = hasFiniteRange(joint) ? 0.5 * (joint.lower + joint.upper) : 0.0;
  }
  return q;
}

Eigen::VectorXd drawAround(const kin::Chain& chain, const Eigen::VectorXd& center, double spread, std::mt19937_64& rng) {
  Eigen::VectorXd q = center;
  for (int k = 0; k < chain.dof(); ++k) {
    const auto& joint = chain.joints()[static_cast<size_t>(k)];
    const double half_range = hasFiniteRange(joint) ? 0.5 * (joint.upper - joint.lower) : M_PI;
    q[k] += (2 * unitUniform(rng) - 1) * spread * half_range;
  }
  return clampToLimits(chain, q);
}

}  // namespace sg::sim
