#pragma once
/// @file
/// The control-point model: everything the runtime controller needs, as stored in the
/// control-point YAML (format "sphereguard-control-points", see docs/control_points.md).
/// Plain data; reading lives in control_yaml.h.
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/config/sphere.h"
#include "sphereguard/kinematics/chain.h"

/// The control-point model and its YAML.
namespace sg::config {

inline constexpr const char* kFormatName = "sphereguard-control-points";  ///< the YAML's `format`
inline constexpr int kFormatVersion = 1;  ///< the YAML's `version` this reader reads and writes

/// A control point: a sphere (center in the frame of `frame`, the moving link's frame;
/// geometric radius r_i) fixed to an arm's link.
struct ControlSphere : Sphere {
  std::string link;                  ///< link the sphere is fixed to
  int frame = 0;                     ///< index of the last joint before it (0 = arm base link)
  double margin = 0;                 ///< m_i; influence radius R_i = r_i + m_i
};

/// A link that carries spheres but is not one of the chain's frames (a hand fixed to the
/// last link, fingers): it rides on frame `frame`, `offset` being the transform from that
/// frame to the link (joints outside the chain frozen at zero). Its spheres' centers are
/// still given in the frame; the offset is what exporters need to give them in the link.
struct AttachedLink {
  std::string link;                  ///< the URDF link
  int frame = 0;                     ///< the chain frame it rides on
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< that frame → the link
};

/// One arm: its kinematic chain, tool frame and control points.
struct ArmModel {
  std::string name;                  ///< "left", "right", ...
  kin::Chain chain;                  ///< joints, origins, axes, limits, base/tip link, tool frame
  std::string tool_frame;            ///< "" when the tip link is the tool
  std::vector<ControlSphere> spheres;  ///< ordered control points
  std::vector<AttachedLink> attached_links;  ///< sphere links that are not chain frames
};

/// A static sphere of a link that does not move with an arm (torso, head); its center is in
/// the root frame.
struct BodySphere : Sphere {
  std::string link;                  ///< the body link it covers
  double margin = 0;                 ///< m_i; influence radius R_i = r_i + m_i
};

/// Where a body link sits: root frame → link frame at the zero configuration.
struct BodyLink {
  std::string link;                  ///< the URDF link
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< root frame → link frame
};

/// A pair of links whose spheres are never compared (adjacent, always touching, never touching).
struct IgnoredPair {
  std::string link_a;                ///< one URDF link
  std::string link_b;                ///< the other
  std::string reason;                ///< "adjacent" | "default" | "always" | "never" | "user"
};

/// Which controller runs.
enum class ControllerMode {
  Paper,    ///< the paper's controller (DESIGN 2.3-2.6)
  Guarded,  ///< the paper's plus the guard, yielding and the floor (DESIGN 2.6a-c)
};
const char* controllerModeName(ControllerMode mode);  ///< "paper" | "guarded"

/// Which arm backs off when the yielding layer (DESIGN 2.6b) finds the two arms blocking
/// each other.
enum class YieldRule {
  Priority,      ///< a fixed arm yields: ControllerParameters::yield_arm
  NearerTarget,  ///< the arm nearer its target yields (needs ArmInput::goal_distance; else Priority)
  FreesSooner,   ///< the arm whose retreat opens the blocking pair's gap faster yields
};
const char* yieldRuleName(YieldRule rule);  ///< "priority" | "nearer_target" | "frees_sooner"

/// The controller's parameters, as the control-point YAML's `controller:` section gives them
/// (the defaults are the ones a file without the key gets).
struct ControllerParameters {
  double rate_hz = 50.0;             ///< control rate (the paper's 50 Hz)
  double v_max = 0.25;               ///< V_max [m/s], sigmoid amplitude
  double alpha = 6.0;                ///< sigmoid shape factor α
  double rho = 0.05;                 ///< repulsion threshold ρ [m] (default margins are ρ/2)
  double damping = 0.05;             ///< λ of the damped least-squares pseudo-inverse
  ControllerMode mode = ControllerMode::Guarded;  ///< paper or guarded
  /// Guard zone (guarded mode): a pair is guarded when its worst-case gap after one tick under
  /// the command, less the clearance, over (m_i + m_j), falls below this (or when the command
  /// would break the guard's promise for it).
  double beta_guard = 0.3;
  /// [m] the guard keeps every pair's sphere gap at least this (0: the spheres may touch).
  /// The spheres enclose the meshes, so this is a floor on the true clearance.
  double guard_clearance = 0.0;
  /// Null-space repulsion for redundant arms (DESIGN 2.6c): the control point is moved away in
  /// the null space of J_e, keeping the end effector's path and speed. YAML key `nullspace`
  /// (older files: `null_space_repulsion`).
  bool nullspace = false;
  bool all_active_pairs = false;     ///< DESIGN 2.6 option: sum over all pairs with β < 1
  bool intra_arm_pairs = false;      ///< also compare spheres within one arm (non-ignored pairs)
  /// Also compare arm spheres with body spheres. Unset: on in guarded mode, off in paper mode
  /// (the paper's B matrix is left × right only) except for a one-arm robot, whose body is
  /// all it is guarded from; set, it holds in both modes.
  std::optional<bool> body_pairs;
  /// Yielding (DESIGN 2.6b, guarded mode only): after a mutual block of `yield_after` seconds
  /// one arm, picked by `yield_rule`, backs off along its own path at `yield_speed` until the
  /// other has passed, then resumes.
  bool yielding = true;
  YieldRule yield_rule = YieldRule::FreesSooner;  ///< which arm yields
  std::string yield_arm = "right";   ///< YieldRule::Priority: the arm that yields (an arm name)
  double yield_after = 1.0;          ///< [s]
  double yield_speed = 0.1;          ///< [m/s] of the yielding arm's tool frame

  /// Whether arm spheres are compared with body spheres: body_pairs, else by mode and arm count.
  bool bodyPairsOn(int arm_count = 2) const { return body_pairs.value_or(mode == ControllerMode::Guarded || arm_count == 1); }
};

/// What the runtime needs of a control-point YAML: the arms' chains and control points, the
/// body's spheres, the pairs never compared and the controller's parameters.
/// runtime::ControllerModel is built from it. The file's metadata (its sources, the fit's
/// metrics) is the tools' business: config::ControlDocument (control_document.h, not
/// installed) is this model plus that.
struct ControlModel {
  std::string robot_name;            ///< the robot's name (the URDF's, or the config's)
  std::vector<ArmModel> arms;        ///< one or two (or more) arms
  std::vector<BodyLink> body_links;  ///< one per link that body spheres name
  std::vector<BodySphere> body;      ///< static spheres, root frame
  std::vector<IgnoredPair> ignored_pairs;  ///< link pairs whose spheres are never compared
  ControllerParameters controller;   ///< the `controller:` section
};

/// The simulation drives two arms. A one-arm robot's model gets a placeholder as its second
/// arm: no joints, no spheres, its tool at the root, named kPlaceholderArmName. The runtime
/// treats such an arm as absent (one-arm mode), the scenarios give it no motion.
inline constexpr const char* kPlaceholderArmName = "(none)";
ArmModel placeholderArm();  ///< such an arm
bool isPlaceholderArm(const ArmModel& arm);  ///< no joints and no spheres
/// Appends the placeholder to a model with one arm; other models are left as they are.
void padToTwoArms(ControlModel& model);
/// Removes placeholders again (a model written to a file names real arms only).
void dropPlaceholderArms(ControlModel& model);
/// A one-arm model padded for the simulation: two arms, the second the placeholder.
bool isPaddedOneArm(const ControlModel& model);

}  // namespace sg::config
