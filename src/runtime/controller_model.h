#pragma once
// The immutable half of the runtime controller (Pinocchio's Model): both arms' chains and
// control spheres, the controller parameters, and which sphere pairs are evaluated each
// tick (ignored and static pairs already removed). Built once, shared by any number of
// Workspaces; nothing in here changes per tick.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "config/control_model.h"
#include "kinematics/chain.h"
#include "runtime/runtime_types.h"

namespace sg::runtime {

// Settings of the runtime that the control-point YAML does not carry.
struct RuntimeOptions {
  // Guard gain k: each guarded gap may shrink by at most this fraction per tick
  // (d_{t+1} ≥ (1 − k) d_t). k = 0.5 halves the remaining gap at most, so a gap decays
  // geometrically and never reaches zero, while an approach from far away is not braked
  // before it is within a tick or two of the contact.
  double guard_gain = 0.5;
  // Joint positions this far outside their limits are still accepted (encoder noise,
  // a limit reached with a small overshoot); beyond it the input is invalid.
  double position_tolerance = 0.01;
  // Below this planned linear speed [m/s] an arm counts as at rest (DESIGN 2.6).
  double at_rest_speed = 1e-6;
};

struct ModelSphere {
  std::string link;
  int frame = 0;                                     // 0 = arm base link, k = link of joint k
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in that frame
  double radius = 0;
  double margin = 0;
  // Upper bound of the distance from the sphere center to any joint axis point of joints
  // 1..frame, over all configurations: the curvature bound of the guard's second-order
  // margin (see guard.h).
  double reach = 0;
};

struct ModelBodySphere {
  std::string link;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // root frame
  double radius = 0;
  double margin = 0;
};

struct ModelArm {
  std::string name;
  kin::Chain chain;
  std::vector<ModelSphere> spheres;
  JointVector lower, upper, max_velocity;            // from the chain's joints
  Eigen::VectorXd radii;                             // spheres[i].radius, for the vectorized β
};

// One evaluated pair. arm_b == kBodyArm means sphere_b indexes the body spheres.
inline constexpr int kBodyArm = -1;
struct SpherePair {
  int arm_a = -1;
  int sphere_a = -1;
  int arm_b = -1;
  int sphere_b = -1;
  bool operator==(const SpherePair&) const = default;
};

class ControllerModel {
 public:
  // `source` names the model in error messages (the YAML path when read from a file).
  // Throws sg::Error(ControlYaml) when the model cannot drive the controller: not two
  // arms, more than kMaxDof joints, a sphere on a frame the chain does not have,
  // non-positive margins or velocity limits.
  explicit ControllerModel(const config::ControlModel& model, RuntimeOptions options = {},
                           const std::string& source = "control model");

  // Reads a control-point YAML (config::readControlYaml) and builds the model from it.
  static ControllerModel fromYaml(const std::filesystem::path& path, RuntimeOptions options = {});

  const ModelArm& arm(int index) const { return arms_[static_cast<size_t>(index)]; }
  int dof(int index) const { return arm(index).chain.dof(); }
  const std::vector<ModelBodySphere>& body() const { return body_; }
  const config::ControllerParameters& parameters() const { return parameters_; }
  const RuntimeOptions& options() const { return options_; }
  double dt() const { return 1.0 / parameters_.rate_hz; }
  // Direction used when two sphere centers coincide: from the right arm's mount to the left's.
  const Eigen::Vector3d& fallbackDirection() const { return fallback_direction_; }

  // Left/right pairs: (β matrix entry) = distance · crossWeight + crossMask, where the
  // weight is 1/(m_i+m_j) and the mask is 0 for evaluated pairs and +inf for ignored or
  // static ones, so the whole n_left × n_right matrix is computed branch-free.
  const Eigen::MatrixXd& crossWeight() const { return cross_weight_; }
  const Eigen::MatrixXd& crossMask() const { return cross_mask_; }
  const std::vector<SpherePair>& crossPairs() const { return cross_pairs_; }
  // Pairs within one arm (only when parameters().intra_arm_pairs) and arm-vs-body pairs
  // (only when parameters().body_pairs).
  const std::vector<SpherePair>& intraPairs() const { return intra_pairs_; }
  const std::vector<SpherePair>& bodyPairs() const { return body_pairs_; }
  int pairCount() const {
    return static_cast<int>(cross_pairs_.size() + intra_pairs_.size() + body_pairs_.size());
  }

 private:
  std::vector<ModelArm> arms_;
  std::vector<ModelBodySphere> body_;
  config::ControllerParameters parameters_;
  RuntimeOptions options_;
  Eigen::Vector3d fallback_direction_ = Eigen::Vector3d::UnitY();
  Eigen::MatrixXd cross_weight_, cross_mask_;
  std::vector<SpherePair> cross_pairs_, intra_pairs_, body_pairs_;
};

}  // namespace sg::runtime
