#pragma once
/// @file
/// The immutable half of the runtime controller (Pinocchio's Model): both arms' chains and
/// control spheres, the controller parameters, and which sphere pairs are evaluated each
/// tick (ignored and static pairs already removed), grouped for a broad phase. Built once,
/// shared by any number of Workspaces; nothing in here changes per tick.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/kinematics/chain.h"
#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

/// Settings of the runtime that the control-point YAML does not carry.
struct RuntimeOptions {
  /// Guard gain k: over the guard's horizon every pair may lose at most this fraction of its
  /// gap above the clearance (d_next − c ≥ (1 − k)(d − c)), so a gap decays geometrically
  /// and never reaches the clearance, while an approach from far away is not braked before
  /// it is within a few ticks of it.
  double guard_gain = 0.5;
  /// Execution assumption of the guard: the command of one tick is held until the next one,
  /// dt = 1/rate_hz, and at most `late_ticks` ticks late. The guard's promise holds for any
  /// hold time in [0, (1 + late_ticks)·dt] (its horizon).
  int late_ticks = 1;
  /// Joint positions this far outside their limits are still accepted (encoder noise,
  /// a limit reached with a small overshoot); beyond it the input is invalid.
  double position_tolerance = 0.01;
  /// The projection (DESIGN 2.6) blends from the at-rest fallback (q̇_rep + J⁺ẋ_o) at
  /// ‖v_o‖ = 0 into the path-keeping projection at ‖v_o‖ ≥ blend_speed [m/s] (smoothstep),
  /// so the command is continuous in v_o.
  double blend_speed = 0.01;
  /// |s| ≤ this: the projected linear velocity is at most this many times the planned one,
  /// forward or backward. The angular part uses clamp(s, −1, 1): never faster than planned.
  double projection_scale_limit = 5.0;
  /// Guarded mode: a pair's repulsion is the sigmoid, but at most this share of the speed at
  /// which the plans close its gap (split over its two ends): the repulsion slows an approach,
  /// never cancels it, and leaves alone pairs the plans do not bring closer. The guard keeps
  /// the clearance; yielding resolves what slowing cannot. 0 turns the cap off (the sigmoid
  /// alone, as in paper mode).
  double approach_share = 0.5;
  /// Guarded mode: the repulsion (and the floor) is shared over the pairs whose β is within
  /// pair_blend of the minimum, with weights 1 − (β − β_min)/pair_blend normalised to sum 1,
  /// so that the command changes continuously when the closest pair changes. 0: the closest
  /// pair alone (paper mode always).
  double pair_blend = 0.1;
  /// Yield episodes one conflict may use: after that many yields the arms still interact,
  /// none starts again until they have stood apart (not interacting) for a block time
  /// (yield_after). An episode that frees nobody would otherwise repeat every block time,
  /// each a back-and-forth of both arms. 2: each arm may yield once. 0: no limit.
  int yield_episodes = 2;
  /// While one arm yields, the guard's least-squares correction (guard.h) weighs a change of
  /// the passing arm's joint velocities 1/passer_guard_share times as much as the yielder's:
  /// the yielder, already backing off, opens the gaps, and the passer is not pushed back
  /// and forth along the path it is being let through. 1: both alike.
  double passer_guard_share = 0.1;
  /// Hysteresis of the guard: this share of the last tick's guard correction (guarded command
  /// minus the command it was given) is added to this tick's command before the guard checks
  /// it, so the correction fades out over a few ticks (0.85: to a fifth in 10) instead of
  /// vanishing as soon as the slowed arms let the next nominal command pass. Without it a
  /// nominal command on the edge of the promise is cut on one tick and let through on the
  /// next, and the arm goes back and forth every other tick. The guard still checks the
  /// result, so the promise does not depend on it. 0: no memory.
  double guard_memory = 0.85;
  /// Yielding (DESIGN 2.6b): an arm whose planned linear speed is below idle_speed [m/s]
  /// counts as idle (at its goal); an arm that wants to move makes no progress while its
  /// tool's speed along the plan (averaged over progress_window [s]) stays below
  /// progress_fraction of the planned speed. The retreat retraces the arm's own recorded path,
  /// one point per history_spacing [m] of tool travel, at most history_capacity points.
  double idle_speed = 0.01;
  /// An arm that reports (ArmInput::goal_distance) being within this of its goal [m] is idle too.
  double arrival_distance = 0.01;
  double progress_fraction = 0.25;     ///< of the planned speed (see idle_speed)
  double progress_window = 0.25;       ///< [s] (see idle_speed)
  double history_spacing = 0.005;      ///< [m] (see idle_speed)
  int history_capacity = 2048;         ///< points (see idle_speed)
};

/// A control sphere (config::ControlSphere: center in the frame of `frame`, 0 = arm base
/// link, k = link of joint k) with what the runtime derives from its arm.
struct ModelSphere : config::ControlSphere {
  /// Upper bound of the distance from the sphere center to any joint axis point of joints
  /// 1..frame, over all configurations: bounds every second derivative of the center (the
  /// guard's curvature term, see guard.h) and the center's speed per unit joint speed.
  double reach = 0;
  int group = -1;                                    ///< index into ControllerModel::groups()
};

/// A body sphere (center in the root frame) with its broad-phase group.
struct ModelBodySphere : config::BodySphere {
  int group = -1;                                    ///< index into ControllerModel::groups()
};

/// One arm as the runtime holds it: its chain, its control points, its limits as vectors.
struct ModelArm {
  std::string name;                                  ///< "left", "right", ... ("" for the empty arm)
  kin::Chain chain;                                  ///< joints, limits, tool frame
  std::vector<ModelSphere> spheres;                  ///< control points, ordered by frame
  JointVector lower;                                 ///< position limits, from the chain's joints
  JointVector upper;                                 ///< position limits, from the chain's joints
  JointVector max_velocity;                          ///< velocity limits, from the chain's joints
  JointVector max_acceleration;                      ///< from the chain's joints; +inf where none is given
  std::array<bool, kMaxDof> prismatic{};             ///< per joint: prismatic (else revolute or continuous)
  /// [s] the longest any joint with an acceleration limit takes to stop from its velocity
  /// limit, max v/a (0 without acceleration limits).
  double longest_stop_time = 0;
};

/// Spheres that move together (one frame of one arm, or one body link): the broad phase
/// bounds all of them by one sphere.
struct SphereGroup {
  int arm = kBodyArm;                                ///< kLeft, kRight or kBodyArm
  int frame = 0;                                     ///< the arm frame (0 for the body)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< in that frame (root frame for the body)
  double spread = 0;                                 ///< ≥ ‖c_i − center‖ (speed bounds)
  double radius = 0;                                 ///< ≥ ‖c_i − center‖ + r_i: the bounding sphere
  /// The bounding capsule: every sphere lies within capsule_radius of the segment
  /// [axis_start, axis_end] (same frame), dist(c_i, segment) + r_i ≤ capsule_radius. The
  /// segment runs along the spheres' principal axis: a link's row of spheres fits it far
  /// tighter than the bounding sphere, which is cheaper to test and is tried first.
  Eigen::Vector3d axis_start = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_end = Eigen::Vector3d::Zero();  ///< (see axis_start)
  double capsule_radius = 0;                         ///< (see axis_start)
  double reach = 0;                                  ///< max reach of its spheres
  int first_member = 0;                              ///< its spheres: groupMembers()[first_member, first_member + member_count)
  int member_count = 0;                              ///< (see first_member)
};

/// Which spheres a pair compares.
enum class PairKind {
  Cross,     ///< a left-arm sphere and a right-arm sphere
  IntraArm,  ///< two spheres of one arm
  Body,      ///< an arm sphere and a body sphere
};

/// An evaluated pair with what its index needs: β = (‖p_a − p_b‖ − radius_sum)·weight.
struct EvaluatedPair {
  SpherePair pair;                                   ///< the two spheres
  double radius_sum = 0;                             ///< r_a + r_b
  double weight = 0;                                 ///< 1/(m_a + m_b)
  double margin_sum = 0;                             ///< m_a + m_b: β < L ⟺ d < radius_sum + L·margin_sum
};

/// The pairs between two groups, a contiguous range of pairs().
struct PairBlock {
  int group_a = 0;                                   ///< one group (an index into groups())
  int group_b = 0;                                   ///< the other
  int begin = 0;                                     ///< its pairs: pairs()[begin, end)
  int end = 0;                                       ///< (see begin)
  PairKind kind = PairKind::Cross;                   ///< what its pairs compare
  double min_weight = 0;                             ///< smallest weight of its pairs
  double inverse_min_weight = 0;                     ///< 1 / min_weight (a gap per unit of β)
  double radius_sum = 0;                             ///< the two groups' bounding-sphere radii
};

/// The immutable half of the runtime controller (Pinocchio's Model): the arms, spheres,
/// pairs and parameters, built once from a control-point model and then only read.
class ControllerModel {
 public:
  /// `source` names the model in error messages (the YAML path when read from a file).
  /// A model of one arm (a single-arm robot guarding against its own body and links) puts
  /// that arm at kLeft and an empty arm (no joints, no spheres) at kRight: the caller gives
  /// it an empty q and gets an empty command back; cross pairs vanish, and the body and
  /// intra-arm pairs do the work.
  /// Throws sg::Error(ControlYaml) when the model cannot drive the controller: not one or two
  /// arms, more than kMaxDof joints, a sphere on a frame the chain does not have,
  /// non-positive margins or velocity limits, a yield_arm that is not an arm.
  explicit ControllerModel(const config::ControlModel& model, RuntimeOptions options = {},
                           const std::string& source = "control model");

  /// Reads a control-point YAML (config::readControlYaml) and builds the model from it.
  static ControllerModel fromYaml(const std::filesystem::path& path, RuntimeOptions options = {});

  /// The robot's arms: 2, or 1 (then arm(kRight) is the empty arm).
  int armCount() const { return arm_count_; }
  const ModelArm& arm(int index) const { return arms_[static_cast<size_t>(index)]; }  ///< kLeft or kRight
  int dof(int index) const { return arm(index).chain.dof(); }  ///< joints of arm kLeft or kRight
  const std::vector<ModelBodySphere>& body() const { return body_; }  ///< the static spheres
  const config::ControllerParameters& parameters() const { return parameters_; }  ///< the YAML's controller section
  const RuntimeOptions& options() const { return options_; }  ///< what the YAML does not carry
  double dt() const { return 1.0 / parameters_.rate_hz; }  ///< [s] one tick
  /// The guard's horizon (1 + late_ticks)·dt.
  double horizon() const { return (1 + options_.late_ticks) * dt(); }
  /// Direction used when two sphere centers coincide: from the right arm's mount to the
  /// left's (one arm: up).
  const Eigen::Vector3d& fallbackDirection() const { return fallback_direction_; }
  /// The arm that yields under YieldRule::Priority.
  int yieldArm() const { return yield_arm_; }

  /// The broad phase's sphere groups (one per arm frame with spheres and per body link).
  const std::vector<SphereGroup>& groups() const { return groups_; }
  /// Sphere indices (into the group's arm's spheres, or body()) of every group, group by group.
  const std::vector<int>& groupMembers() const { return group_members_; }
  /// Every evaluated pair, block by block: left/right pairs always; pairs within one arm
  /// when parameters().intra_arm_pairs; arm/body pairs when parameters().bodyPairsOn(armCount()).
  const std::vector<EvaluatedPair>& pairs() const { return pairs_; }
  const std::vector<PairBlock>& blocks() const { return blocks_; }  ///< pairs() by group pair
  int pairCount() const { return static_cast<int>(pairs_.size()); }  ///< evaluated pairs
  int pairCount(PairKind kind) const;  ///< evaluated pairs of one kind

 private:
  /// The sphere groups of the broad phase (one per arm frame and per body link).
  void buildGroups();
  void buildPairs(const config::ControlModel& model, const std::string& source);

  int arm_count_ = 2;
  std::vector<ModelArm> arms_;            ///< always two: [kLeft], [kRight]
  std::vector<ModelBodySphere> body_;
  config::ControllerParameters parameters_;
  RuntimeOptions options_;
  Eigen::Vector3d fallback_direction_ = Eigen::Vector3d::UnitY();
  int yield_arm_ = kRight;
  std::vector<SphereGroup> groups_;
  std::vector<int> group_members_;
  std::vector<EvaluatedPair> pairs_;
  std::vector<PairBlock> blocks_;
};

}  // namespace sg::runtime
