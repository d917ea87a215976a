#pragma once
/// @file
/// The runtime self-collision avoidance controller (DESIGN.md 2.3-2.6c) for two arms, or for
/// one arm against its body and its own links (ControllerModel: then kRight is an empty arm,
/// its q empty and its command empty; docs/runtime.md "One-arm robots").
///
///   sg::runtime::Controller controller(sg::runtime::ControllerModel::fromYaml("robot.yaml"));
///   sg::runtime::Input input = controller.makeInput();
///   sg::runtime::Output output = controller.makeOutput();
///   every tick: fill input.arms[kLeft/kRight].q and .twist, then
///     controller.update(input, output);  → output.qdot[kLeft/kRight], output.status
///
/// Ruckig-style input/output and result code, Pinocchio-style model/workspace split: the
/// free function update(model, workspace, input, output) is the same call without the
/// owning object. After construction, update() allocates nothing and never throws.
///
/// Execution assumption: update() is called once per tick of 1/rate_hz, with the joint
/// positions the robot has reached, and its command is held until the next call, which may
/// come up to RuntimeOptions::late_ticks ticks late. The guard's promise (guard.h) holds for
/// that whole hold time. The workspace remembers each arm's path and progress between ticks
/// (for yielding) and the last command (for the acceleration limits); call reset() when the
/// motion restarts from elsewhere (reset(q̇_L, q̇_R) when the arms are moving then).
///
/// Acceleration limits (max_acceleration per joint, in the control-point YAML): every command
/// is within a_k·dt of the previous one on every joint. The arm cannot stop at once, so the
/// guard's promise covers the braking path as well: after the command is held (up to the late
/// tick), both arms decelerate with every joint in proportion, reaching zero together and none
/// above its limit, and along that whole path no pair loses more than the promised share of
/// its gap above the clearance. When nothing better keeps the promise the command is that
/// braking (status Stopped), which the previous tick's promise already covers. Invalid input
/// still gets a zero command, whatever the limits.
///
/// One tick:
///  1. forward kinematics, J_e, world sphere centers of both arms;
///  2. β_min and its pair over every evaluated pair (left/right; body pairs in guarded mode or
///     when controller.body_pairs; intra-arm pairs when enabled), with a broad phase;
///  3. yielding (guarded mode, DESIGN 2.6b): progress of each arm, mutual-block detection,
///     which arm backs off;
///  4. β_min < 1: repulsive speed v (the sigmoid, continuous through β = 0), v·u on the left
///     control point, −v·u on the right one, q̇_rep = J_c⁺ v_k on joints 1..frame, distal
///     joints zero (all_active_pairs: summed over every pair with β < 1);
///  5. per arm, the bounded projection (DESIGN 2.6): with w = smoothstep(‖v_o‖/blend_speed)
///     and s = clamp(1 + ẋ_rep,lin·v_o/‖v_o‖², ±projection_scale_limit),
///         q̇ = (1 − w)·q̇_rep + J_e⁺[(1 − w)·ẋ_o + w·(s·v_o, clamp(s, −1, 1)·ω_o)],
///     continuous in v_o from 0 (the at-rest fallback q̇_rep + J_e⁺ẋ_o) up (the paper's
///     path-keeping projection). Then, with nullspace, the null-space term (DESIGN 2.6c); in
///     guarded mode the floor: the command's repulsive part (q̇ − J_e⁺ẋ_o) moves the control
///     point along the pair normal at least as fast as q̇_rep alone does (the at-rest
///     fallback), adding the least joint motion that makes up a shortfall. The yielding arm
///     gets its retreat + q̇_rep instead. β_min ≤ 0 (predicted collision): q̇ = q̇_rep only;
///  6. velocity limits (uniform scaling per arm), then the box of this tick: acceleration
///     limits around the previous command, and position limits (no joint may pass a limit
///     within dt = 1/rate_hz, nor be too fast to stop before it at its acceleration limit);
///  7. guarded mode: the guard (guard.h) on the pairs the command would break or that come
///     into the guard zone, every other pair checked, the command scaled if it must.
#include "sphereguard/runtime/controller_io.h"
#include "sphereguard/runtime/controller_model.h"
#include "sphereguard/runtime/runtime_types.h"
#include "sphereguard/runtime/workspace.h"

namespace sg::runtime {

/// One control tick (the steps above): reads `input`, writes the command and diagnostics to
/// `output`, returns output.status. `workspace` must be made for `model` (Workspace(model))
/// and carries the arms' paths and last command from tick to tick. Allocates nothing and
/// never throws; invalid input (NaN, wrong sizes, positions beyond the limits) gives a zero
/// command and Status::InvalidInput.
Status update(const ControllerModel& model, Workspace& workspace, const Input& input, Output& output);

/// The model and its workspace in one object: `Controller c(ControllerModel::fromYaml(f));`
/// then `c.update(input, output)` every tick.
class Controller {
 public:
  /// Takes the model and makes its workspace (the only allocation).
  explicit Controller(ControllerModel model);

  /// Input/Output sized for this model (zero positions and twists).
  Input makeInput() const;
  Output makeOutput() const;  ///< zero commands, sized for this model

  /// One tick: runtime::update on this controller's model and workspace.
  Status update(const Input& input, Output& output) { return runtime::update(model_, workspace_, input, output); }
  /// The same, returning a new Output (allocates: for tests and scripts, not a real-time loop).
  Output update(const Input& input) {
    Output output = makeOutput();
    update(input, output);
    return output;
  }
  /// Forgets the recorded paths and the yielding state (Workspace::reset).
  void reset() { workspace_.reset(); }
  /// The same, with the arms moving at these joint velocities (Workspace::reset): false, and
  /// the arms taken to be at rest, when a size or value is wrong.
  bool reset(const JointVector& left_velocity, const JointVector& right_velocity) {
    return workspace_.reset(left_velocity, right_velocity);
  }

  const ControllerModel& model() const { return model_; }  ///< the model it runs
  const Workspace& workspace() const { return workspace_; }  ///< its state after the last tick

 private:
  ControllerModel model_;
  Workspace workspace_;
};

}  // namespace sg::runtime
