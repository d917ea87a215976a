#include "sphereguard/config/rpy.h"

#include <cmath>

namespace sg::config {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) {
  // At gimbal lock only yaw - roll is defined: put it all in yaw.
  const double epsilon = 1e-12;
  const double pitch = std::atan2(-r(2, 0), std::sqrt(r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0)));
  double roll = 0, yaw = 0;
  if (std::abs(pitch) > M_PI / 2 - epsilon) {
    yaw = std::atan2(-r(0, 1), r(1, 1));
    roll = 0.0;
  } else {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  }
  return {roll, pitch, yaw};
}

}  // namespace sg::config
