#pragma once
// Fixed capacities and the small vector types of the runtime controller. Every per-tick
// buffer has a compile-time maximum size so that Eigen keeps it inline (no heap), which
// is what makes Controller::update allocation-free.
#include <Eigen/Core>

namespace sg::runtime {

inline constexpr int kMaxDof = 12;          // joints per arm
inline constexpr int kMaxGuardPairs = 8;    // pairs the guard constrains in one tick (closest first)
inline constexpr int kArmCount = 2;         // left (0) and right (1)
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
using BothArmsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kMaxDof, 1>;
using Twist = Eigen::Matrix<double, 6, 1>;  // linear (0-2) then angular (3-5), root frame
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof>;
using TipJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

}  // namespace sg::runtime
