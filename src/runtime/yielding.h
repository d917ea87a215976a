#pragma once
// The yielding layer of DESIGN 2.6b: a controller that keeps both planned paths and only
// changes speeds can deadlock (both arms slow to zero facing each other). Each tick this
// layer
//  1. observes each arm: how fast its tool progressed along its plan since the last tick
//     (averaged), whether it is idle (at its goal) or blocked (wants to move, no progress),
//     and records its path (joint positions, one per RuntimeOptions::history_spacing of
//     tool travel);
//  2. detects a mutual block: the arms interact (a left/right pair has β < 1) and no arm
//     that wants to move has made progress, for controller.yield_after seconds;
//  3. picks the arm that yields: an idle arm that stands in the way of a blocked one,
//     otherwise by controller.yield_rule (fixed priority, the arm nearer its target, or the
//     arm whose retreat opens the blocking pair's gap faster);
//  4. lets it retrace its own recorded path backwards at controller.yield_speed while the
//     arms still interact (Retreat), wait where it is once they do not (Hold), and resume its
//     plan when the other arm has passed (reached its goal). If the yielder runs out of path
//     while the other is still blocked, the roles swap.
// Deterministic (a function of the inputs so far) and allocation-free. The guard still
// checks every command, the retreat included.
#include "sphereguard/runtime/controller_io.h"
#include "sphereguard/runtime/controller_model.h"
#include "sphereguard/runtime/pair_scan.h"
#include "sphereguard/runtime/workspace.h"

namespace sg::runtime {

// Step 1 (before the commands; needs this tick's forward kinematics).
void observeArms(const ControllerModel& model, Workspace& workspace, const Input& input);

// Steps 2-3 and the phase changes; returns the arm that yields this tick (−1: none).
int updateYielding(const ControllerModel& model, Workspace& workspace, const Input& input, const ClosestPair& closest);

// The yielding arm's retreat: joint velocities back along its recorded path (zero in Hold or
// when the path is used up), along the path's direction. Pops the points it has reached, and
// those it has been carried beyond along the path (toward the point before): heading back to
// one of those would be an advance.
void retreatVelocity(const ControllerModel& model, Workspace& workspace, int arm, const JointVector& q,
                     JointVector& qdot);

// After the commands: records each arm's path point when its tool has moved far enough
// (not the yielding arm's: it is retracing).
void recordPaths(const ControllerModel& model, Workspace& workspace, const Input& input, int yielder);

}  // namespace sg::runtime
