#include "sphereguard/model/control_model_builder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/source_hash.h"
#include "sphereguard/config/xrdf.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "sphereguard/robot/arm_naming.h"
#include "sphereguard/robot/tree_kinematics.h"

namespace sg::model {
namespace {

// Where a sphere-carrying link ends up in the control model.
struct Placement {
  int arm = -1;  // index into model.arms; -1 = body
  int frame = 0;
  bool attached = false;                                           // not a chain frame itself
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();       // frame → link (attached)
};

void warn(const BuildOptions& options, const std::string& text) {
  if (options.warnings != nullptr) options.warnings->push_back(text);
}

std::pair<double, double> sampleRange(const robot::Joint& joint) {
  const bool unlimited = joint.kind == robot::JointKind::Continuous || !std::isfinite(joint.lower) ||
                         !std::isfinite(joint.upper) || (joint.lower == 0 && joint.upper == 0 && joint.kind != robot::JointKind::Prismatic);
  if (unlimited) return {-M_PI, M_PI};
  return {joint.lower, joint.upper};
}

double homeValue(const robot::Joint& joint) {
  const auto [lower, upper] = sampleRange(joint);
  return (0 >= lower && 0 <= upper) ? 0.0 : 0.5 * (lower + upper);
}

// The robot's spheres per link, in each link's frame, for the pair sampling.
struct LinkBalls {
  size_t link_index;
  std::string link;
  std::vector<fit::Sphere> spheres;
  double margin = 0;
};

// `with_margins`: influence spheres (r + m), the zone where the controller acts.
bool linksTouch(const LinkBalls& a, const LinkBalls& b, const std::vector<Eigen::Isometry3d>& poses,
                bool with_margins = false) {
  const double extra = with_margins ? a.margin + b.margin : 0.0;
  const Eigen::Isometry3d& pa = poses[a.link_index];
  const Eigen::Isometry3d& pb = poses[b.link_index];
  for (const auto& sa : a.spheres) {
    const Eigen::Vector3d ca = pa * sa.center;
    for (const auto& sb : b.spheres) {
      const double reach = sa.radius + sb.radius + extra;
      if ((ca - pb * sb.center).squaredNorm() < reach * reach) return true;
    }
  }
  return false;
}

// True when one link is an ancestor of the other (they lie on one branch of the tree).
bool isAncestor(const robot::RobotModel& robot, const std::string& ancestor, std::string link) {
  while (true) {
    if (link == ancestor) return true;
    const robot::Link& l = robot.link(link);
    if (l.parent_joint.empty()) return false;
    link = robot.findJoint(l.parent_joint)->parent_link;
  }
}

bool onOneBranch(const robot::RobotModel& robot, const std::string& a, const std::string& b) {
  return isAncestor(robot, a, b) || isAncestor(robot, b, a);
}

// Links joined by fixed joints form one rigid body: its representative is the top link.
std::string rigidRoot(const robot::RobotModel& robot, const std::string& link) { return robot.movingAncestor(link).first; }

std::vector<config::IgnoredPair> generateIgnoredPairs(const robot::RobotModel& robot, const std::vector<LinkBalls>& balls,
                                                      const BuildOptions& options) {
  const robot::TreeKinematics tree(robot);
  std::vector<config::IgnoredPair> pairs;
  const size_t n = balls.size();
  std::vector<std::vector<bool>> decided(n, std::vector<bool>(n, false));
  auto add = [&](size_t i, size_t j, const char* reason) {
    decided[i][j] = decided[j][i] = true;
    pairs.push_back({balls[i].link, balls[j].link, reason});
  };

  // Adjacent: same rigid body, or rigid bodies joined by one movable joint.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const std::string body_i = rigidRoot(robot, balls[i].link);
      const std::string body_j = rigidRoot(robot, balls[j].link);
      auto parentBody = [&](const std::string& body) -> std::string {
        const robot::Link& top = robot.link(body);
        if (top.parent_joint.empty()) return "";
        return rigidRoot(robot, robot.findJoint(top.parent_joint)->parent_link);
      };
      if (body_i == body_j || parentBody(body_i) == body_j || parentBody(body_j) == body_i) add(i, j, "adjacent");
    }

  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> q;
  for (const auto* joint : tree.movableJoints()) q.push_back(homeValue(*joint));
  tree.poses(q, poses);
  // Only along one branch (as "never" below): two arms that touch at the zero pose (a dual
  // UR10e stretched out, its arms overlapping) are a collision to prevent, not a default.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (!decided[i][j] && onOneBranch(robot, balls[i].link, balls[j].link) && linksTouch(balls[i], balls[j], poses))
        add(i, j, "default");

  if (options.pair_samples <= 0) return pairs;
  std::mt19937_64 rng(options.pair_seed);
  // "always" on the geometric spheres, "never" on the influence spheres: both err towards
  // comparing a pair, since an ignored pair is one the controller cannot protect.
  std::vector<std::vector<int>> touches(n, std::vector<int>(n, 0));
  std::vector<std::vector<int>> near(n, std::vector<int>(n, 0));
  for (int sample = 0; sample < options.pair_samples; ++sample) {
    for (size_t k = 0; k < q.size(); ++k) {
      const auto [lower, upper] = sampleRange(*tree.movableJoints()[k]);
      q[k] = std::uniform_real_distribution<double>(lower, upper)(rng);
    }
    tree.poses(q, poses);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        if (!decided[i][j]) {
          if (linksTouch(balls[i], balls[j], poses)) ++touches[i][j];
          if (linksTouch(balls[i], balls[j], poses, true)) ++near[i][j];
        }
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (!decided[i][j] && touches[i][j] == options.pair_samples) add(i, j, "always");
  // "Never touched in N random poses" is only trusted along one branch of the tree (links
  // of one arm, or an arm and the body it hangs from). Links on different branches — the two
  // arms — are exactly the pairs the dual-arm controller exists for: random poses rarely bring
  // two arms together, so sampling would wrongly ignore every left/right pair.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (!decided[i][j] && near[i][j] == 0 && onOneBranch(robot, balls[i].link, balls[j].link)) add(i, j, "never");
  // Within each other's influence in every pose yet touching in none (an arm's second link
  // beside the torso it hangs from): compared, the pair would repel forever and hold the arm
  // wherever it stands, and no pose would be a rest pose. Same one-branch trust as "never".
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (!decided[i][j] && near[i][j] == options.pair_samples && touches[i][j] == 0 &&
          onOneBranch(robot, balls[i].link, balls[j].link))
        add(i, j, "always_near");
  return pairs;
}

std::vector<config::ArmModel> buildArms(const robot::RobotModel& robot, const robot::RobotConfig& config) {
  if (config.arms.empty()) throw Error(ErrorKind::RobotConfig, config.file.string(), "arms", "no arm to build");
  std::vector<config::ArmModel> arms;
  for (const auto& spec : config.arms) {
    config::ArmModel arm;
    arm.name = spec.name;
    const kin::Chain chain = robot.chain(spec.base, spec.tip, spec.tool);
    std::vector<kin::ChainJoint> joints = chain.joints();
    for (auto& joint : joints) joint.max_acceleration = config.accelerationOf(joint.name, joint.max_velocity);
    arm.chain = kin::Chain(chain.baseLink(), chain.mount(), std::move(joints), chain.tipLink(), chain.tipOffset());
    arm.tool_frame = spec.tool;
    arms.push_back(std::move(arm));
  }
  return arms;
}

// Where a link's spheres go: the arm frame it is, or the arm frame it hangs from, even when
// the config lists it among body_links (links fitted outside the arms' chains): a gripper
// finger moves with the hand, and as a static sphere at its zero-pose place it would be an
// obstacle the hand can never leave. Links that hang from no moving arm frame are the
// static body, and so is a listed link that is an arm's base (a torso both arms stand on
// belongs to neither).
Placement placeLink(const robot::RobotModel& robot, const std::vector<config::ArmModel>& arms,
                    const std::set<std::string>& body_links, const std::string& link_name, const BuildOptions& options) {
  Placement placement;
  const bool listed = body_links.count(link_name) > 0;
  Eigen::Isometry3d ancestor_to_link = Eigen::Isometry3d::Identity();
  std::vector<std::string> frozen_joints;
  for (const robot::Link* current = &robot.link(link_name);;) {
    for (size_t a = 0; a < arms.size(); ++a) {
      const int frame = arms[a].chain.frameOfLink(current->name);
      if (frame > 0 || (frame == 0 && current->name == link_name && !listed)) {
        placement.arm = static_cast<int>(a);
        placement.frame = frame;
        placement.attached = current->name != link_name;
        placement.offset = ancestor_to_link;
        // A link on a prismatic joint of its own (a finger) was fitted over that joint's whole
        // travel (fit/joint_sweep.h): at 0 its spheres still cover it. Any other frozen joint
        // moves the link away from them.
        const robot::Joint* own = robot.findJoint(robot.link(link_name).parent_joint);
        const bool swept = frozen_joints.size() == 1 && own != nullptr && own->name == frozen_joints.front() &&
                           own->kind == robot::JointKind::Prismatic;
        if (!frozen_joints.empty() && !swept)
          warn(options, "link " + link_name + " moves with joint(s) outside every arm (" + frozen_joints.front() +
                            (frozen_joints.size() > 1 ? ", ..." : "") + "): its spheres ride on arm " + arms[a].name +
                            " frame " + std::to_string(frame) + " with those joints at 0");
        return placement;
      }
    }
    if (current->parent_joint.empty()) return placement;  // reached the root: body
    const robot::Joint& joint = *robot.findJoint(current->parent_joint);
    if (joint.movable()) frozen_joints.push_back(joint.name);
    ancestor_to_link = joint.origin * ancestor_to_link;
    current = &robot.link(joint.parent_link);
  }
}

// Every link's spheres into the model: on its arm's frame (control points ordered along each
// chain, frame by frame, the set's order within a frame), or as static body spheres at the
// zero pose. Returns the links' spheres for the pair sampling.
std::vector<LinkBalls> placeSpheres(const robot::RobotModel& robot, const robot::RobotConfig& config,
                                    const fit::SphereSet& spheres, const BuildOptions& options,
                                    config::ControlModel& model) {
  const std::set<std::string> body_links(config.body_links.begin(), config.body_links.end());
  std::vector<LinkBalls> balls;
  std::vector<config::ControlSphere> arm_spheres;
  std::vector<int> arm_of_sphere;
  std::set<std::string> seen_links;
  for (const auto& link : spheres.links) {
    if (link.spheres.empty()) continue;
    if (robot.findLink(link.link) == nullptr)
      throw Error(ErrorKind::Urdf, spheres.source.empty() ? robot.urdfPath().string() : spheres.source, "link " + link.link,
                  "has spheres but is not a link of " + robot.urdfPath().string());
    if (!seen_links.insert(link.link).second)
      throw Error(ErrorKind::Urdf, spheres.source, "link " + link.link, "appears twice in the sphere set");
    const double margin = config.marginOf(link.link);
    balls.push_back({0, link.link, link.spheres, margin});
    const Placement placement = placeLink(robot, model.arms, body_links, link.link, options);
    if (placement.arm < 0) {
      const Eigen::Isometry3d pose = robot.zeroPose(link.link);
      model.body_links.push_back({link.link, pose});
      for (const auto& s : link.spheres) model.body.push_back({{pose * s.center, s.radius}, link.link, margin});
      if (body_links.count(link.link) == 0)
        warn(options, "link " + link.link + " is in no arm: its spheres are static body spheres (zero pose)");
      continue;
    }
    config::ArmModel& arm = model.arms[static_cast<size_t>(placement.arm)];
    if (placement.attached) arm.attached_links.push_back({link.link, placement.frame, placement.offset});
    for (const auto& s : link.spheres) {
      arm_spheres.push_back({{placement.offset * s.center, s.radius}, link.link, placement.frame, margin});
      arm_of_sphere.push_back(placement.arm);
    }
  }
  std::vector<size_t> order(arm_spheres.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return arm_spheres[a].frame < arm_spheres[b].frame; });
  for (size_t i : order) model.arms[static_cast<size_t>(arm_of_sphere[i])].spheres.push_back(arm_spheres[i]);
  for (const auto& arm : model.arms)
    if (arm.spheres.empty()) warn(options, "arm " + arm.name + " has no spheres: the controller cannot protect it");
  return balls;
}

// The fit's metrics of every link that has them (an imported set was never measured: no
// zeros posing as metrics).
std::vector<config::LinkMetrics> linkMetrics(const fit::SphereSet& spheres) {
  std::vector<config::LinkMetrics> metrics;
  for (const auto& link : spheres.links) {
    if (link.spheres.empty()) continue;
    const fit::Metrics& m = link.metrics;
    if (m.n == 0) continue;
    config::LinkMetrics out;
    static_cast<config::SphereMetrics&>(out) = m;
    // Totals' terms, not in the YAML: the model reads back as it was built.
    out.geometry_volume = out.union_volume = out.excess_volume = out.surface_area = 0;
    out.link = link.link;
    out.n = static_cast<int>(link.spheres.size());
    metrics.push_back(out);
  }
  return metrics;
}

// The URDF and the meshes of the fitted geometry, hashed (a missing mesh is left out, said).
void hashSources(const robot::RobotModel& robot, robot::GeometryKind kind, const BuildOptions& options,
                 config::ControlDocument& model) {
  std::vector<std::filesystem::path> meshes;
  for (const auto& link : robot.links())
    for (const auto& element : link.geometry(kind).elements)
      if (element.shape == robot::GeometryElement::Shape::Mesh && !element.source.empty()) {
        if (std::filesystem::is_regular_file(element.source))
          meshes.emplace_back(element.source);
        else
          warn(options, "mesh " + element.source + " of link " + link.name + " is missing: not in the source hash");
      }
  const config::SourceFiles files = config::hashSourceFiles(robot.urdfPath(), meshes);
  model.source_hash = files.hash;
  model.source_files = files.relative_paths;
}

// The caller's extra pairs: both names must be URDF links, and carry spheres for the pair to
// matter; a pair already ignored is not listed twice.
void addExtraIgnoredPairs(const robot::RobotModel& robot, const std::vector<LinkBalls>& balls,
                          const BuildOptions& options, config::ControlModel& model) {
  std::set<std::string> with_spheres;
  for (const auto& b : balls) with_spheres.insert(b.link);
  std::set<std::pair<std::string, std::string>> present;
  for (const auto& p : model.ignored_pairs) present.insert(std::minmax(p.link_a, p.link_b));
  for (const auto& p : options.extra_ignored_pairs) {
    bool usable = true;
    for (const std::string* name : {&p.link_a, &p.link_b}) {
      if (robot.findLink(*name) == nullptr) {
        warn(options, "ignored pair " + p.link_a + " / " + p.link_b + ": no link '" + *name + "' in the URDF: dropped");
        usable = false;
        break;
      }
      if (with_spheres.count(*name) == 0) {
        usable = false;  // a link without spheres is never compared anyway
        break;
      }
    }
    if (!usable || p.link_a == p.link_b) continue;
    if (present.insert(std::minmax(p.link_a, p.link_b)).second) model.ignored_pairs.push_back({p.link_a, p.link_b, "user"});
  }
}

}  // namespace

config::ControlDocument buildControlModel(const robot::RobotModel& robot, const robot::RobotConfig& config,
                                          const fit::SphereSet& spheres, const BuildOptions& options) {
  config::ControlDocument model;
  model.robot_name = config.robot.empty() ? robot.name() : config.robot;
  model.urdf = robot.urdfPath().string();
  model.geometry = robot::geometryKindName(config.geometry);
  model.arms = buildArms(robot, config);
  std::vector<LinkBalls> balls = placeSpheres(robot, config, spheres, options, model);

  model.controller = config.controller;
  // A one-arm robot can hit only its body and itself: unless the config says otherwise its
  // controller compares its own links too (two joints apart or more, not ignored).
  if (model.arms.size() == 1 && !config.intra_arm_pairs_given) model.controller.intra_arm_pairs = true;
  model.metrics = linkMetrics(spheres);
  if (options.hash_sources) hashSources(robot, config.geometry, options, model);
  if (options.generate_ignored_pairs) {
    const robot::TreeKinematics tree(robot);
    for (auto& b : balls) b.link_index = tree.indexOf(b.link);
    model.ignored_pairs = generateIgnoredPairs(robot, balls, options);
  }
  addExtraIgnoredPairs(robot, balls, options, model);
  return model;
}

fit::SphereSet readForeignSpheres(const std::string& format, const std::filesystem::path& file, BuildOptions& build,
                                  std::vector<std::string>& warnings) {
  if (format == "curobo" || format == "xrdf") {
    const config::CuroboSpheres curobo = format == "xrdf" ? config::readXrdf(file) : config::readCuroboSpheres(file);
    warnings.insert(warnings.end(), curobo.warnings.begin(), curobo.warnings.end());
    build.extra_ignored_pairs.insert(build.extra_ignored_pairs.end(), curobo.self_collision_ignore.begin(),
                                     curobo.self_collision_ignore.end());
    return sphereSetFromLinkSpheres(curobo.links, format + ": " + file.string(), "imported " + format);
  }
  fit::SphereSet set = fit::readUrdfSpheres(file);
  if (!set.note.empty()) warnings.push_back(set.note);
  return set;
}

fit::SphereSet sphereSetFromLinkSpheres(const std::vector<config::LinkSphereList>& links, const std::string& source,
                                        const std::string& method) {
  fit::SphereSet set;
  set.source = source;
  for (const auto& list : links) {
    fit::LinkSpheres out;
    out.link = list.link;
    out.method = method;
    for (const auto& s : list.spheres) out.spheres.push_back({s.center, s.radius});
    out.metrics.n = static_cast<int>(out.spheres.size());
    set.links.push_back(std::move(out));
  }
  return set;
}

robot::RobotConfig proposeRobotConfig(const robot::RobotModel& robot) {
  robot::RobotConfig config;
  config.file = robot.urdfPath();
  config.robot = robot.name();
  const auto arms = robot::proposeNamedArms(robot);
  if (arms.empty())
    throw Error(ErrorKind::Arm, robot.urdfPath().string(), "arms",
                "no chain of >= 6 movable joints found: give a robot config (--config) naming the arms");
  for (const auto& arm : arms) config.arms.push_back(arm.spec);
  return config;
}

}  // namespace sg::model
