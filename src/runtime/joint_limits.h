#pragma once
// Joint velocity and position limits of a command (DESIGN 2.6, last step).
#include "runtime/runtime_types.h"

namespace sg::runtime {

// Scales `qdot` uniformly (direction kept) so that |q̇_k| ≤ max_velocity_k; returns the
// factor applied (1 when already inside).
double scaleToVelocityLimits(JointVector& qdot, const JointVector& max_velocity);

// Per-joint velocity box for one tick: a command inside it neither exceeds the velocity
// limits nor carries a joint past a position limit within dt. Zero is always inside (a
// joint slightly beyond its limit may stop there; it is not pushed back).
void velocityBox(const JointVector& q, const JointVector& lower, const JointVector& upper,
                 const JointVector& max_velocity, double dt, JointVector& box_lower, JointVector& box_upper);

// Clamps each joint of `qdot` into the box.
void clampToBox(JointVector& qdot, const JointVector& box_lower, const JointVector& box_upper);

}  // namespace sg::runtime
