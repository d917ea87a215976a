#include "runtime/joint_limits.h"

#include <algorithm>
#include <cmath>

namespace sg::runtime {

double scaleToVelocityLimits(JointVector& qdot, const JointVector& max_velocity) {
  double factor = 1.0;
  for (Eigen::Index k = 0; k < qdot.size(); ++k) {
    const double speed = std::abs(qdot[k]);
    if (speed > max_velocity[k]) factor = std::min(factor, max_velocity[k] / speed);
  }
  if (factor < 1.0) qdot *= factor;
  return factor;
}

void velocityBox(const JointVector& q, const JointVector& lower, const JointVector& upper,
                 const JointVector& max_velocity, double dt, JointVector& box_lower, JointVector& box_upper) {
  box_lower.resize(q.size());
  box_upper.resize(q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    box_lower[k] = std::min(0.0, std::max(-max_velocity[k], (lower[k] - q[k]) / dt));
    box_upper[k] = std::max(0.0, std::min(max_velocity[k], (upper[k] - q[k]) / dt));
  }
}

void clampToBox(JointVector& qdot, const JointVector& box_lower, const JointVector& box_upper) {
  qdot = qdot.cwiseMax(box_lower).cwiseMin(box_upper);
}

}  // namespace sg::runtime
