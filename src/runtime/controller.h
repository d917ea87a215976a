#pragma once
// The runtime self-collision avoidance controller (DESIGN.md 2.3-2.6a) for two arms.
//
//   sg::runtime::Controller controller(sg::runtime::ControllerModel::fromYaml("robot.yaml"));
//   sg::runtime::Input input = controller.makeInput();
//   sg::runtime::Output output = controller.makeOutput();
//   every tick: fill input.arms[kLeft/kRight].q and .twist, then
//     controller.update(input, output);  → output.qdot[kLeft/kRight], output.status
//
// Ruckig-style input/output and result code, Pinocchio-style model/workspace split: the
// free function update(model, workspace, input, output) is the same call without the
// owning object. After construction, update() allocates nothing and never throws.
//
// One tick:
//  1. forward kinematics, J_e, world sphere centers of both arms;
//  2. β for every evaluated pair (left/right, and intra-arm / arm-vs-body when enabled),
//     β_min and its pair;
//  3. β_min < 1: repulsive speed v (V_max when β_min ≤ 0), v·u on the left control point,
//     −v·u on the right one, q̇_rep = J_c⁺ v_k on joints 1..frame, distal joints zero
//     (all_active_pairs: summed over every pair with β < 1);
//  4. per arm: s = 1 + ẋ_rep,lin·v_o/‖v_o‖², q̇ = J_e⁺(s·ẋ_o) (+ (q̇_rep − J_e⁺J_e q̇_rep)
//     with null_space_repulsion). An arm at rest (‖v_o‖ ≈ 0) gets q̇_rep + J_e⁺ẋ_o: the
//     repulsion directly, and the planned angular velocity (the only part of the plan
//     left) still tracked, instead of dropping it. β_min ≤ 0 (predicted collision): q̇ =
//     q̇_rep only, the plan is dropped;
//  5. velocity limits (uniform scaling per arm), then position limits (no joint may pass
//     a limit within dt = 1/rate_hz);
//  6. mode Guarded: the guard (guard.h) on the pairs with β < β_guard.
#include <array>

#include "runtime/controller_model.h"
#include "runtime/runtime_types.h"
#include "runtime/workspace.h"

namespace sg::runtime {

enum class Status {
  Ok,                  // no pair in a repulsion zone: the plan is tracked
  Repulsing,           // some pair has β < 1 (or the guard acted): command modified
  Stopped,             // the guard found no safe motion but stopping (command ≈ 0)
  PredictedCollision,  // β_min ≤ 0: spheres touch; repulsion only, the plan is dropped
  InvalidInput,        // NaN/inf, wrong sizes or positions beyond the limits: zero command
};

const char* statusName(Status status);

struct ArmInput {
  JointVector q;                       // joint positions (size = the arm's dof)
  Twist twist = Twist::Zero();         // planned end-effector twist ẋ_o, linear first, root frame
};

struct Input {
  std::array<ArmInput, kArmCount> arms;  // [kLeft], [kRight]
};

struct ArmDiagnostics {
  double gamma = 0;                    // γ [rad] (0 without repulsion on this arm)
  double s = 1;                        // projection scale (1 without repulsion or at rest)
  bool at_rest = false;                // ‖v_o‖ ≈ 0: q̇_rep applied directly
  double velocity_scale = 1;           // uniform factor of the velocity-limit step
};

struct Diagnostics {
  double beta_min = 0;                 // over all evaluated pairs (+inf when there are none)
  SpherePair pair;                     // its pair (arm, sphere index each; arm_b = kBodyArm for the body)
  double repulsive_speed = 0;          // v
  std::array<ArmDiagnostics, kArmCount> arms{};
  bool guard_acted = false;
  double guard_scale = 1;              // final scaling of the guard toward stopping
  int guard_pair_count = 0;
  std::array<SpherePair, kMaxGuardPairs> guard_pairs{};
  std::array<double, kMaxGuardPairs> guard_gaps{};  // their gaps d at this tick [m]
};

struct Output {
  std::array<JointVector, kArmCount> qdot;  // joint velocity commands
  Status status = Status::Ok;
  Diagnostics diagnostics;
};

Status update(const ControllerModel& model, Workspace& workspace, const Input& input, Output& output);

class Controller {
 public:
  explicit Controller(ControllerModel model);

  // Input/Output sized for this model (zero positions and twists).
  Input makeInput() const;
  Output makeOutput() const;

  Status update(const Input& input, Output& output) { return runtime::update(model_, workspace_, input, output); }
  Output update(const Input& input) {
    Output output = makeOutput();
    update(input, output);
    return output;
  }

  const ControllerModel& model() const { return model_; }
  const Workspace& workspace() const { return workspace_; }

 private:
  ControllerModel model_;
  Workspace workspace_;
};

}  // namespace sg::runtime
