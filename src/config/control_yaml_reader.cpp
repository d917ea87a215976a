// The strict reader of the control-point YAML (see control_yaml.h for what it rejects).
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/control_yaml.h"
#include "sphereguard/config/controller_parameters_yaml.h"
#include "sphereguard/config/strict_yaml.h"

namespace sg::config {
namespace {

using strict::fail;
using strict::indexPath;
using strict::MapView;
using strict::Source;

bool parseJointType(const std::string& name, kin::JointType& type) {
  for (auto candidate : {kin::JointType::Revolute, kin::JointType::Continuous, kin::JointType::Prismatic})
    if (name == kin::jointTypeName(candidate)) {
      type = candidate;
      return true;
    }
  return false;
}

std::string nonEmptyName(const Source& source, const YAML::Node& node, const std::string& path) {
  std::string name = strict::string(source, node, path);
  if (name.empty()) fail(source, node.Mark(), path, "must not be empty");
  return name;
}

int frameIndex(const Source& source, const YAML::Node& node, const std::string& path, const std::string& arm, int dof) {
  const long long frame = strict::integer(source, node, path);
  if (frame < 0 || frame > dof)
    fail(source, node.Mark(), path,
         "frame " + std::to_string(frame) + " is out of range: arm '" + arm + "' has frames 0.." + std::to_string(dof));
  return static_cast<int>(frame);
}

// An arm's joints, in chain order; `frame_links` gets each joint's link (the base is in it).
std::vector<kin::ChainJoint> readJoints(const Source& source, const MapView& map, const std::string& arm, int dof,
                                        std::set<std::string>& frame_links, std::vector<RpyAsRead>& rpys) {
  const YAML::Node joints_node = strict::sequence(source, map.required("joints"), map.child("joints"));
  strict::requireLength(source, joints_node, map.child("joints"), static_cast<size_t>(dof), "dof = " + std::to_string(dof));
  std::vector<kin::ChainJoint> joints;
  std::set<std::string> joint_names;
  for (size_t i = 0; i < joints_node.size(); ++i) {
    const std::string joint_path = indexPath(map.child("joints"), i);
    const MapView joint_map(source, joints_node[i], joint_path, {"name", "type", "link", "origin", "axis"});
    kin::ChainJoint joint;
    joint.name = nonEmptyName(source, joint_map.required("name"), joint_map.child("name"));
    if (!joint_names.insert(joint.name).second)
      fail(source, joint_map.required("name").Mark(), joint_map.child("name"), "duplicate joint name '" + joint.name + "'");
    const YAML::Node type_node = joint_map.required("type");
    const std::string type = strict::string(source, type_node, joint_map.child("type"));
    if (!parseJointType(type, joint.type))
      fail(source, type_node.Mark(), joint_map.child("type"),
           "unknown joint type '" + type + "' (expected revolute, continuous or prismatic)");
    joint.link = nonEmptyName(source, joint_map.required("link"), joint_map.child("link"));
    if (!frame_links.insert(joint.link).second)
      fail(source, joint_map.required("link").Mark(), joint_map.child("link"),
           "link '" + joint.link + "' is already a frame of arm '" + arm + "'");
    joint.origin = strict::pose(source, joint_map.required("origin"), joint_map.child("origin"), &rpys);
    const YAML::Node axis_node = joint_map.required("axis");
    joint.axis = strict::vector3(source, axis_node, joint_map.child("axis"));
    if (joint.axis.norm() < 1e-9) fail(source, axis_node.Mark(), joint_map.child("axis"), "must not be the zero vector");
    joints.push_back(joint);
  }
  return joints;
}

// The per-joint lists lower, upper, max_velocity and (optional) max_acceleration.
void readJointLimits(const Source& source, const MapView& map, std::vector<kin::ChainJoint>& joints) {
  const std::string dof_text = "dof = " + std::to_string(joints.size());
  auto limitList = [&](const char* key) {
    const YAML::Node list = strict::sequence(source, map.required(key), map.child(key));
    strict::requireLength(source, list, map.child(key), joints.size(), dof_text);
    return list;
  };
  const YAML::Node lower = limitList("lower");
  const YAML::Node upper = limitList("upper");
  const YAML::Node max_velocity = limitList("max_velocity");
  for (size_t i = 0; i < joints.size(); ++i) {
    kin::ChainJoint& joint = joints[i];
    const std::string lower_path = indexPath(map.child("lower"), i);
    const std::string upper_path = indexPath(map.child("upper"), i);
    if (joint.type == kin::JointType::Continuous) {
      joint.lower = strict::number(source, lower[i], lower_path);
      joint.upper = strict::number(source, upper[i], upper_path);
    } else {
      joint.lower = strict::finite(source, lower[i], lower_path);
      joint.upper = strict::finite(source, upper[i], upper_path);
    }
    if (joint.upper < joint.lower)
      fail(source, upper[i].Mark(), upper_path, "must be >= lower[" + std::to_string(i) + "] (" + lower[i].Scalar() + ")");
    joint.max_velocity = strict::positive(source, max_velocity[i], indexPath(map.child("max_velocity"), i));
  }
  // Optional: files written before acceleration limits existed get the documented default.
  if (map.optional("max_acceleration")) {
    const YAML::Node max_acceleration = limitList("max_acceleration");
    for (size_t i = 0; i < joints.size(); ++i)
      joints[i].max_acceleration =
          strict::positive(source, max_acceleration[i], indexPath(map.child("max_acceleration"), i));
  } else {
    for (auto& joint : joints) joint.max_acceleration = kin::defaultAcceleration(joint.max_velocity);
  }
}

// The links riding on the arm's frames; returns each one's frame by name.
std::map<std::string, int> readAttachedLinks(const Source& source, const MapView& map, const std::set<std::string>& frame_links,
                                             ArmModel& arm, std::vector<RpyAsRead>& rpys) {
  const YAML::Node attached = strict::sequence(source, map.required("attached_links"), map.child("attached_links"));
  std::map<std::string, int> attached_frames;
  for (size_t i = 0; i < attached.size(); ++i) {
    const std::string entry_path = indexPath(map.child("attached_links"), i);
    const MapView entry(source, attached[i], entry_path, {"link", "frame", "offset"});
    AttachedLink link;
    link.link = nonEmptyName(source, entry.required("link"), entry.child("link"));
    if (frame_links.count(link.link) > 0)
      fail(source, entry.required("link").Mark(), entry.child("link"),
           "link '" + link.link + "' is a frame of arm '" + arm.name + "' already, not an attached link");
    if (attached_frames.count(link.link) > 0)
      fail(source, entry.required("link").Mark(), entry.child("link"), "duplicate attached link '" + link.link + "'");
    link.frame = frameIndex(source, entry.required("frame"), entry.child("frame"), arm.name, arm.chain.dof());
    link.offset = strict::pose(source, entry.required("offset"), entry.child("offset"), &rpys);
    attached_frames[link.link] = link.frame;
    arm.attached_links.push_back(link);
  }
  return attached_frames;
}

// The arm's control points: each on a link of the arm, with the frame that link is on.
void readArmSpheres(const Source& source, const MapView& map, const std::map<std::string, int>& attached_frames,
                    ArmModel& arm) {
  const YAML::Node spheres = strict::sequence(source, map.required("spheres"), map.child("spheres"));
  for (size_t i = 0; i < spheres.size(); ++i) {
    const std::string sphere_path = indexPath(map.child("spheres"), i);
    const MapView entry(source, spheres[i], sphere_path, {"link", "frame", "center", "radius", "margin"});
    ControlSphere sphere;
    const YAML::Node link_node = entry.required("link");
    sphere.link = nonEmptyName(source, link_node, entry.child("link"));
    const YAML::Node frame_node = entry.required("frame");
    sphere.frame = frameIndex(source, frame_node, entry.child("frame"), arm.name, arm.chain.dof());
    const int chain_frame = arm.chain.frameOfLink(sphere.link);
    const auto attached_it = attached_frames.find(sphere.link);
    if (chain_frame < 0 && attached_it == attached_frames.end())
      fail(source, link_node.Mark(), entry.child("link"),
           "link '" + sphere.link + "' is not in arm '" + arm.name + "' (neither a frame of its chain nor an attached link)");
    const int expected_frame = chain_frame >= 0 ? chain_frame : attached_it->second;
    if (sphere.frame != expected_frame)
      fail(source, frame_node.Mark(), entry.child("frame"),
           "link '" + sphere.link + "' is on frame " + std::to_string(expected_frame) + " of arm '" + arm.name +
               "', not " + std::to_string(sphere.frame));
    sphere.center = strict::vector3(source, entry.required("center"), entry.child("center"));
    sphere.radius = strict::positive(source, entry.required("radius"), entry.child("radius"));
    sphere.margin = strict::nonNegative(source, entry.required("margin"), entry.child("margin"));
    arm.spheres.push_back(sphere);
  }
}

ArmModel readArm(const Source& source, const std::string& name, const YAML::Node& node, const std::string& path,
                 std::vector<RpyAsRead>& rpys, std::vector<AxisAsRead>& axes) {
  const MapView map(source, node, path,
                    {"base_link", "tip_link", "tool_frame", "mount", "tip_offset", "dof", "joints", "lower", "upper",
                     "max_velocity", "max_acceleration", "attached_links", "spheres"});
  ArmModel arm;
  arm.name = name;
  const std::string base_link = nonEmptyName(source, map.required("base_link"), map.child("base_link"));
  const std::string tip_link = nonEmptyName(source, map.required("tip_link"), map.child("tip_link"));
  arm.tool_frame = strict::string(source, map.required("tool_frame"), map.child("tool_frame"));
  const Eigen::Isometry3d mount = strict::pose(source, map.required("mount"), map.child("mount"), &rpys);
  const Eigen::Isometry3d tip_offset = strict::pose(source, map.required("tip_offset"), map.child("tip_offset"), &rpys);

  const YAML::Node dof_node = map.required("dof");
  const long long dof = strict::integer(source, dof_node, map.child("dof"));
  if (dof < 1 || dof > 64) fail(source, dof_node.Mark(), map.child("dof"), "must be between 1 and 64");

  std::set<std::string> frame_links{base_link};
  std::vector<kin::ChainJoint> joints = readJoints(source, map, name, static_cast<int>(dof), frame_links, rpys);
  readJointLimits(source, map, joints);
  std::vector<Eigen::Vector3d> axes_read;
  for (const auto& joint : joints) axes_read.push_back(joint.axis);
  arm.chain = kin::Chain(base_link, mount, std::move(joints), tip_link, tip_offset);
  for (size_t i = 0; i < axes_read.size(); ++i) axes.push_back({arm.chain.joints()[i].axis, axes_read[i]});

  const std::map<std::string, int> attached_frames = readAttachedLinks(source, map, frame_links, arm, rpys);
  readArmSpheres(source, map, attached_frames, arm);
  return arm;
}

void readBody(const Source& source, const YAML::Node& node, const std::string& path, ControlDocument& model) {
  const MapView map(source, node, path, {"links", "spheres"});
  const YAML::Node links = strict::sequence(source, map.required("links"), map.child("links"));
  std::set<std::string> names;
  for (size_t i = 0; i < links.size(); ++i) {
    const MapView entry(source, links[i], indexPath(map.child("links"), i), {"link", "pose"});
    BodyLink link;
    link.link = nonEmptyName(source, entry.required("link"), entry.child("link"));
    if (!names.insert(link.link).second)
      fail(source, entry.required("link").Mark(), entry.child("link"), "duplicate body link '" + link.link + "'");
    link.pose = strict::pose(source, entry.required("pose"), entry.child("pose"), &model.rpy_as_read);
    model.body_links.push_back(link);
  }
  const YAML::Node spheres = strict::sequence(source, map.required("spheres"), map.child("spheres"));
  for (size_t i = 0; i < spheres.size(); ++i) {
    const MapView entry(source, spheres[i], indexPath(map.child("spheres"), i), {"link", "center", "radius", "margin"});
    BodySphere sphere;
    const YAML::Node link_node = entry.required("link");
    sphere.link = nonEmptyName(source, link_node, entry.child("link"));
    if (names.count(sphere.link) == 0)
      fail(source, link_node.Mark(), entry.child("link"), "link '" + sphere.link + "' is not listed in body.links");
    sphere.center = strict::vector3(source, entry.required("center"), entry.child("center"));
    sphere.radius = strict::positive(source, entry.required("radius"), entry.child("radius"));
    sphere.margin = strict::nonNegative(source, entry.required("margin"), entry.child("margin"));
    model.body.push_back(sphere);
  }
}

// Every link the model knows: arm frames, tips, tools, attached links and body links.
std::set<std::string> knownLinks(const ControlModel& model) {
  std::set<std::string> links;
  for (const auto& arm : model.arms) {
    links.insert(arm.chain.baseLink());
    links.insert(arm.chain.tipLink());
    if (!arm.tool_frame.empty()) links.insert(arm.tool_frame);
    for (const auto& joint : arm.chain.joints()) links.insert(joint.link);
    for (const auto& attached : arm.attached_links) links.insert(attached.link);
  }
  for (const auto& body : model.body_links) links.insert(body.link);
  return links;
}

void readIgnoredPairs(const Source& source, const YAML::Node& node, const std::string& path, ControlModel& model) {
  const YAML::Node list = strict::sequence(source, node, path);
  const std::set<std::string> known = knownLinks(model);
  std::set<std::pair<std::string, std::string>> seen;
  for (size_t i = 0; i < list.size(); ++i) {
    const MapView entry(source, list[i], indexPath(path, i), {"link_a", "link_b", "reason"});
    IgnoredPair pair;
    for (auto [key, target] : {std::pair{"link_a", &pair.link_a}, std::pair{"link_b", &pair.link_b}}) {
      const YAML::Node name_node = entry.required(key);
      *target = nonEmptyName(source, name_node, entry.child(key));
      if (known.count(*target) == 0)
        fail(source, name_node.Mark(), entry.child(key), "unknown link '" + *target + "' (not in any arm or the body)");
    }
    if (pair.link_a == pair.link_b)
      fail(source, entry.required("link_b").Mark(), entry.child("link_b"), "a link cannot be paired with itself");
    const YAML::Node reason_node = entry.required("reason");
    pair.reason = strict::string(source, reason_node, entry.child("reason"));
    if (pair.reason != "adjacent" && pair.reason != "default" && pair.reason != "always" && pair.reason != "never" &&
        pair.reason != "always_near" && pair.reason != "user")
      fail(source, reason_node.Mark(), entry.child("reason"),
           "unknown reason '" + pair.reason + "' (expected adjacent, default, always, never, always_near or user)");
    const auto key = std::minmax(pair.link_a, pair.link_b);
    if (!seen.insert({key.first, key.second}).second)
      fail(source, list[i].Mark(), indexPath(path, i), "duplicate pair " + pair.link_a + " / " + pair.link_b);
    model.ignored_pairs.push_back(pair);
  }
}

void readMetrics(const Source& source, const YAML::Node& node, const std::string& path, ControlDocument& model) {
  const YAML::Node list = strict::sequence(source, node, path);
  for (size_t i = 0; i < list.size(); ++i) {
    const MapView entry(source, list[i], indexPath(path, i),
                        {"link", "n", "surface_coverage", "gap_max", "gap_p95", "volume_ratio", "excess_ratio",
                         "protrusion_max", "fit_seconds", "certified_gap_bound", "certification_growth"});
    LinkMetrics m;
    m.link = nonEmptyName(source, entry.required("link"), entry.child("link"));
    const YAML::Node n_node = entry.required("n");
    const long long n = strict::integer(source, n_node, entry.child("n"));
    if (n < 0 || n > 1000000) fail(source, n_node.Mark(), entry.child("n"), "must be a sphere count >= 0");
    m.n = static_cast<int>(n);
    for (auto [key, target] :
         {std::pair{"surface_coverage", &m.surface_coverage}, std::pair{"gap_max", &m.gap_max},
          std::pair{"gap_p95", &m.gap_p95}, std::pair{"volume_ratio", &m.volume_ratio},
          std::pair{"excess_ratio", &m.excess_ratio}, std::pair{"protrusion_max", &m.protrusion_max},
          std::pair{"fit_seconds", &m.fit_seconds}, std::pair{"certified_gap_bound", &m.certified_gap_bound},
          std::pair{"certification_growth", &m.certification_growth}})
      *target = strict::nonNegative(source, entry.required(key), entry.child(key));
    if (m.surface_coverage > 1)
      fail(source, entry.required("surface_coverage").Mark(), entry.child("surface_coverage"), "must be <= 1 (a fraction)");
    model.metrics.push_back(m);
  }
}

ControlDocument readDocument(const Source& source, const YAML::Node& root) {
  const MapView map(source, root, "",
                    {"format", "version", "robot", "urdf", "robot_config", "package_dirs", "source_hash", "source_files",
                     "geometry", "arms", "body", "ignored_pairs", "controller", "metrics"});
  // Format and version first: a file of another format should not be reported as 20 schema errors.
  const YAML::Node format_node = map.required("format");
  const std::string format = strict::string(source, format_node, "format");
  if (format != kFormatName)
    fail(source, format_node.Mark(), "format", "unsupported format '" + format + "' (expected " + kFormatName + ")");
  const YAML::Node version_node = map.required("version");
  const long long version = strict::integer(source, version_node, "version");
  if (version != kFormatVersion)
    fail(source, version_node.Mark(), "version",
         "unsupported version " + std::to_string(version) + " (this sphereguard reads version " +
             std::to_string(kFormatVersion) + ")");

  ControlDocument model;
  model.robot_name = nonEmptyName(source, map.required("robot"), "robot");
  model.urdf = strict::string(source, map.required("urdf"), "urdf");
  if (const auto node = map.optional("robot_config")) model.robot_config = strict::string(source, *node, "robot_config");
  if (const auto node = map.optional("package_dirs")) {
    const MapView dirs = strict::anyKeyMap(source, *node, "package_dirs");  // named: entries() must outlive the loop
    for (const auto& entry : dirs.entries())
      model.package_dirs.emplace_back(entry.key, nonEmptyName(source, entry.value, dirs.child(entry.key)));
  }
  const YAML::Node hash_node = map.required("source_hash");
  model.source_hash = strict::string(source, hash_node, "source_hash");
  if (!model.source_hash.empty()) {
    const std::string prefix = "sha256:";
    const bool well_formed = model.source_hash.size() == prefix.size() + 64 && model.source_hash.starts_with(prefix) &&
                             model.source_hash.find_first_not_of("0123456789abcdef", prefix.size()) == std::string::npos;
    if (!well_formed)
      fail(source, hash_node.Mark(), "source_hash", "must be \"sha256:\" followed by 64 lower-case hex digits, or \"\"");
  }
  const YAML::Node files = strict::sequence(source, map.required("source_files"), "source_files");
  for (size_t i = 0; i < files.size(); ++i)
    model.source_files.push_back(nonEmptyName(source, files[i], indexPath("source_files", i)));
  const YAML::Node geometry_node = map.required("geometry");
  model.geometry = strict::string(source, geometry_node, "geometry");
  if (model.geometry != "collision" && model.geometry != "visual")
    fail(source, geometry_node.Mark(), "geometry", "must be collision or visual, got '" + model.geometry + "'");

  const YAML::Node arms_node = map.required("arms");
  const MapView arms = strict::anyKeyMap(source, arms_node, "arms");
  if (arms.entries().empty()) fail(source, arms_node.Mark(), "arms", "must name at least one arm");
  for (const auto& entry : arms.entries())
    model.arms.push_back(readArm(source, entry.key, entry.value, arms.child(entry.key), model.rpy_as_read,
                                 model.axes_as_read));

  if (auto body = map.optional("body")) readBody(source, *body, "body", model);
  if (auto pairs = map.optional("ignored_pairs")) readIgnoredPairs(source, *pairs, "ignored_pairs", model);
  ControllerYamlContext controller_context;
  for (const auto& arm : model.arms) controller_context.arm_names.push_back(arm.name);
  model.controller = readControllerParameters(source, map.required("controller"), "controller", controller_context);
  if (auto metrics = map.optional("metrics")) readMetrics(source, *metrics, "metrics", model);
  return model;
}

// Where the file's first two documents start; only the events that matter are recorded.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  std::vector<YAML::Mark> marks;
};

}  // namespace

ControlDocument parseControlDocument(std::string_view text, const std::string& file_label) {
  const Source source{file_label};
  const std::string yaml(text);
  YAML::Node document;
  try {
    // Count the documents with at most two parser steps instead of YAML::LoadAll: on some
    // malformed input (a stray ',' at the top level, found by fuzz/control_yaml_fuzzer)
    // yaml-cpp 0.7's parser reports a document without consuming anything, and LoadAll
    // loops forever, allocating.
    std::istringstream stream(yaml);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
    if (starts.marks.empty()) fail(source, YAML::Mark::null_mark(), "", "empty file: not a control-point YAML");
    if (starts.marks.size() > 1) fail(source, starts.marks[1], "", "more than one YAML document");
    document = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    fail(source, e.mark, "(syntax)", "malformed YAML: " + e.msg);
  }
  try {
    return readDocument(source, document);
  } catch (const YAML::Exception& e) {  // defensive: our accessors should never let one through
    fail(source, e.mark, "", "unexpected YAML structure: " + e.msg);
  }
}

ControlDocument readControlDocument(const std::filesystem::path& path) {
  return parseControlDocument(readFile(path), path.string());
}

// The runtime's reader checks the whole file as the tools' does, then keeps the model.
ControlModel parseControlYaml(std::string_view text, const std::string& file_label) {
  ControlDocument document = parseControlDocument(text, file_label);
  return std::move(static_cast<ControlModel&>(document));
}

ControlModel readControlYaml(const std::filesystem::path& path) { return parseControlYaml(readFile(path), path.string()); }

}  // namespace sg::config
