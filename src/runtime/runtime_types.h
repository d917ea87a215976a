#pragma once
/// @file
/// Fixed capacities and the small vector types of the runtime controller. Every per-tick
/// buffer has a compile-time maximum size so that Eigen keeps it inline (no heap), which
/// is what makes Controller::update allocation-free.
#include <Eigen/Core>

/// The runtime controller: one update() per control tick.
namespace sg::runtime {

inline constexpr int kMaxDof = 12;          ///< joints per arm
inline constexpr int kMaxGuardPairs = 16;   ///< pairs the guard constrains in one tick (most urgent first)
inline constexpr int kArmCount = 2;         ///< left (0) and right (1)
inline constexpr int kLeft = 0;             ///< index of the left arm in every per-arm array
inline constexpr int kRight = 1;            ///< index of the right arm (a one-arm model: the absent arm)
inline constexpr int kBodyArm = -1;         ///< SpherePair::arm_b of a pair with a body sphere

/// One arm's joint positions or velocities (at most kMaxDof, stored inline).
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
/// Both arms' joint values stacked, left first.
using BothArmsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kMaxDof, 1>;
using Twist = Eigen::Matrix<double, 6, 1>;  ///< linear (0-2) then angular (3-5), root frame
/// Linear Jacobian of a point fixed to an arm link (3 × dof).
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof>;
/// Geometric Jacobian J_e of an arm's tool frame (6 × dof, linear rows first).
using TipJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

/// One evaluated sphere pair: sphere `sphere_a` of arm `arm_a` and sphere `sphere_b` of arm
/// `arm_b` (the same arm for an intra-arm pair), or of the body when arm_b == kBodyArm.
/// For a left/right pair, a is the left arm.
struct SpherePair {
  int arm_a = -1;     ///< kLeft, kRight
  int sphere_a = -1;  ///< index into that arm's spheres
  int arm_b = -1;     ///< kLeft, kRight, or kBodyArm
  int sphere_b = -1;  ///< index into that arm's spheres, or into the body spheres
  /// Same arms and spheres.
  bool operator==(const SpherePair&) const = default;
};

}  // namespace sg::runtime
