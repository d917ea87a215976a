#pragma once
// Joint velocity, acceleration and position limits of a command (DESIGN 2.6, last step).
#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

// Scales `qdot` uniformly (direction kept) so that |q̇_k| ≤ max_velocity_k; returns the
// factor applied (1 when already inside).
double scaleToVelocityLimits(JointVector& qdot, const JointVector& max_velocity);

// Per-joint box of the commands allowed this tick, given the previous command:
//   - velocity: |q̇_k| ≤ max_velocity_k;
//   - acceleration: |q̇_k − q̇_prev,k| ≤ max_acceleration_k·dt (+inf: no limit);
//   - position: a joint that moves at q̇_k for dt and then brakes at max_acceleration_k
//     stops before its limit, q̇·dt + q̇²/(2a) ≤ room (q̇·dt ≤ room without a limit); a joint
//     slightly beyond its limit may stop there, it is not pushed back.
// Without acceleration limits zero is always inside. With them the acceleration box wins
// where the two disagree (a previous command the position or velocity box no longer
// admits): the box is then the acceleration box's nearest point to the other.
void velocityBox(const JointVector& q, const JointVector& previous, const JointVector& lower, const JointVector& upper,
                 const JointVector& max_velocity, const JointVector& max_acceleration, double dt, JointVector& box_lower,
                 JointVector& box_upper);

// The fastest speed toward a limit `room` away that can still stop there after holding it
// for dt and braking at `acceleration` (room/dt when the acceleration is unlimited).
double stoppableSpeed(double room, double acceleration, double dt);

// Time both arms need to stop from `previous` when every joint decelerates in proportion,
// reaching zero together, none above its acceleration limit: max_k |q̇_k|/a_k.
double proportionalStopTime(const JointVector& previous, const JointVector& max_acceleration);

// The next command of that braking: q̇_prev·(1 − dt/T) for stop time T, zero when T ≤ dt.
void brakingCommand(const JointVector& previous, double stop_time, double dt, JointVector& command);

// Clamps each joint of `qdot` into the box.
void clampToBox(JointVector& qdot, const JointVector& box_lower, const JointVector& box_upper);

}  // namespace sg::runtime
