#pragma once
// Roll-pitch-yaw in the URDF convention (R = Rz(yaw)·Ry(pitch)·Rx(roll)), and the one
// choice of rpy per rotation that survives text round trips.
#include <Eigen/Geometry>

namespace sg::config {

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

}  // namespace sg::config
