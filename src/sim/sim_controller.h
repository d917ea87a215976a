#pragma once
// The one interface through which every controller the simulation compares is plugged in:
// `none` (nominal tracking J⁺ẋ_o), `paper` and `guarded` (the runtime library's two modes)
// and `apf` (a classic artificial potential field baseline).
#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"
#include "sphereguard/runtime/controller_io.h"
#include "sphereguard/sim/planner.h"

namespace sg::sim {

enum class ControllerKind { None, Paper, Guarded, Apf };
const char* controllerKindName(ControllerKind kind);
ControllerKind parseControllerKind(const std::string& name);  // throws sg::Error(Usage)
inline constexpr std::array<ControllerKind, 4> kAllControllers = {ControllerKind::None, ControllerKind::Paper,
                                                                 ControllerKind::Guarded, ControllerKind::Apf};

// What a controller sees of one arm at the start of a tick.
struct ArmTickState {
  Eigen::VectorXd q;
  kin::ChainPose pose;           // forward kinematics at q
  Eigen::MatrixXd tip_jacobian;  // 6 × dof
  Twist planned = Twist::Zero(); // the nominal planner's ẋ_o
  double goal_distance = 0;      // [m] of the tool from the planner's target
};

struct ControllerOutput {
  std::array<Eigen::VectorXd, 2> qdot;  // joint velocity per arm (sized by the caller)
  double beta_min = std::numeric_limits<double>::quiet_NaN();  // the controller's own β_min (NaN: none)
  double repulsive_speed = std::numeric_limits<double>::quiet_NaN();
  double gamma = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 2> scale{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  // What the controller did this tick, in the runtime's words for every controller (the
  // baselines say Ok or Repulsing).
  runtime::Status status = runtime::Status::Ok;
};

class SimController {
 public:
  virtual ~SimController() = default;
  virtual ControllerKind kind() const = 0;
  // One tick: fills out.qdot[0..1] (already sized to each arm's dof).
  virtual void step(const std::array<ArmTickState, 2>& arms, ControllerOutput& out) = 0;
};

struct ApfParameters {
  double eta = 2e-4;              // [m³/s·…] repulsive gain η of ½η(1/d − 1/d₀)²
  double influence = 0.10;        // [m] d₀: sphere gap at which repulsion starts
  double min_distance = 0.005;    // [m] d is clamped here so the gradient stays finite at contact
};

// Controller for `kind` on `model` (the runtime's ControllerModel is built inside for
// paper/guarded, with model.controller's parameters and the requested mode).
std::unique_ptr<SimController> makeController(ControllerKind kind, const config::ControlModel& model,
                                              const ApfParameters& apf = {});

// Damped least-squares J⁺ẋ = Jᵀ(JJᵀ + λ²I)⁻¹ẋ of a 6 × n tip Jacobian (n ≤ runtime::kMaxDof),
// by runtime::dampedLeastSquares.
Eigen::VectorXd dampedPseudoInverseSolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& x, double damping);

}  // namespace sg::sim
