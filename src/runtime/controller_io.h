#pragma once
/// @file
/// What a control loop gives the controller each tick and what it gets back (Ruckig's
/// input/output and result code).
#include <array>
#include <limits>

#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

/// What a tick did; update() returns it and Output::status holds it.
enum class Status {
  Ok,                  ///< no pair in a repulsion zone: the plan is tracked
  Repulsing,           ///< some pair has β < 1 (or the guard acted): command modified
  Yielding,            ///< the arms blocked each other: one backs off along its path (DESIGN 2.6b)
  Stopped,             ///< the guard found no safe motion but stopping (command ≈ 0)
  PredictedCollision,  ///< β_min ≤ 0: spheres touch; repulsion only, the plan is dropped
  InvalidInput,        ///< NaN/inf, wrong sizes or positions beyond the limits: zero command
};

/// "ok", "repulsing", "yielding", "stopped", "predicted_collision", "invalid_input".
const char* statusName(Status status);

/// One arm's state and plan at this tick.
struct ArmInput {
  JointVector q;                       ///< joint positions (size = the arm's dof)
  Twist twist = Twist::Zero();         ///< planned end-effector twist ẋ_o, linear first, root frame
  /// Optional: how far the arm still is from its goal [m] (for YieldRule::NearerTarget); NaN
  /// when the caller does not know.
  double goal_distance = std::numeric_limits<double>::quiet_NaN();
};

/// What the control loop gives update() each tick (Controller::makeInput sizes it).
struct Input {
  std::array<ArmInput, kArmCount> arms;  ///< [kLeft], [kRight] (one-arm model: [kRight].q empty)
};

/// How the tick treated one arm (for logs and plots; the command does not depend on it).
struct ArmDiagnostics {
  double gamma = 0;                    ///< γ [rad] (0 without repulsion on this arm)
  double s = 1;                        ///< projection scale, bounded (1 without repulsion or at rest)
  double blend = 1;                    ///< weight of the projection against the at-rest fallback
  bool at_rest = false;                ///< ‖v_o‖ = 0: the at-rest fallback alone
  double floor_added = 0;              ///< [m/s] repulsion the floor added along the pair normal
  double nullspace_speed = 0;          ///< [m/s] separation the null-space term gives the control point
  double velocity_scale = 1;           ///< uniform factor of the velocity-limit step
  double progress = 0;                 ///< [m/s] the tool's averaged speed along its plan
  bool blocked = false;                ///< wants to move but makes no progress
};

/// The tick's sensitivity index, repulsion, guard and yielding, for logs and plots.
struct Diagnostics {
  double beta_min = 0;                 ///< exact below 1; at or above 1 a lower bound (+inf: no pairs)
  SpherePair pair;                     ///< its pair (arm, sphere index each; arm_b = kBodyArm for the body)
  double repulsive_speed = 0;          ///< v
  std::array<ArmDiagnostics, kArmCount> arms{};  ///< [kLeft], [kRight]
  bool guard_acted = false;            ///< the guard changed the command
  double guard_scale = 1;              ///< final scaling of the guard toward stopping
  int guard_violations = 0;            ///< pairs whose promise the nominal command broke
  int guard_pairs_checked = 0;         ///< pairs the guard evaluated one by one (the rest: broad phase)
  int guard_pair_count = 0;            ///< pairs the guard constrained (at most kMaxGuardPairs)
  std::array<SpherePair, kMaxGuardPairs> guard_pairs{};  ///< those pairs, the first guard_pair_count
  std::array<double, kMaxGuardPairs> guard_gaps{};  ///< their sphere gaps d at this tick [m]
  int yielding_arm = -1;               ///< the arm backing off (−1: none)
  double blocked_time = 0;             ///< [s] of the current mutual block
};

/// What update() returns each tick (Controller::makeOutput sizes it).
struct Output {
  std::array<JointVector, kArmCount> qdot;  ///< joint velocity commands
  Status status = Status::Ok;          ///< the value update() returned
  Diagnostics diagnostics;             ///< why the command is what it is
};

}  // namespace sg::runtime
