// The writer of the control-point YAML: plain string building in a fixed key order, so
// the bytes depend only on the model (see control_document.h for the round-trip guarantee).
#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/rpy.h"
#include "sphereguard/config/yaml_text.h"

namespace sg::config {
namespace {

// The rpy to print for `rotation`: the one the file gave when the model was read and the
// rotation is still the matrix made of it, else a fresh conversion.
Eigen::Vector3d rpyToWrite(const Eigen::Matrix3d& rotation, const std::vector<RpyAsRead>& rpy_as_read) {
  for (const auto& entry : rpy_as_read)
    if (entry.rotation == rotation) return entry.rpy;
  return rpyFromRotation(rotation);
}

std::string poseText(const std::vector<RpyAsRead>& rpys, const Eigen::Isometry3d& pose) {
  return "{xyz: " + yamlVector(pose.translation()) + ", rpy: " + yamlVector(rpyToWrite(pose.linear(), rpys)) + "}";
}

// The axis to print: as the file gave it when the chain still holds its normalization.
Eigen::Vector3d axisToWrite(const Eigen::Vector3d& axis, const std::vector<AxisAsRead>& axes_as_read) {
  for (const auto& entry : axes_as_read)
    if (entry.normalized == axis) return entry.as_read;
  return axis;
}

std::string numberList(const std::vector<double>& values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + formatDouble(values[i]);
  return text + "]";
}

void writeArm(std::string& out, const ArmModel& arm, const std::vector<RpyAsRead>& rpys,
              const std::vector<AxisAsRead>& axes) {
  const kin::Chain& chain = arm.chain;
  out += "  " + yamlString(arm.name) + ":\n";
  out += "    base_link: " + yamlString(chain.baseLink()) + "\n";
  out += "    tip_link: " + yamlString(chain.tipLink()) + "\n";
  out += "    tool_frame: " + yamlString(arm.tool_frame) + "\n";
  out += "    mount: " + poseText(rpys, chain.mount()) + "\n";
  out += "    tip_offset: " + poseText(rpys, chain.tipOffset()) + "\n";
  out += "    dof: " + std::to_string(chain.dof()) + "\n";
  out += "    joints:" + std::string(chain.joints().empty() ? " []" : "") + "\n";
  std::vector<double> lower, upper, max_velocity, max_acceleration;
  for (const auto& joint : chain.joints()) {
    out += "      - name: " + yamlString(joint.name) + "\n";
    out += "        type: " + std::string(kin::jointTypeName(joint.type)) + "\n";
    out += "        link: " + yamlString(joint.link) + "\n";
    out += "        origin: " + poseText(rpys, joint.origin) + "\n";
    out += "        axis: " + yamlVector(axisToWrite(joint.axis, axes)) + "\n";
    lower.push_back(joint.lower);
    upper.push_back(joint.upper);
    max_velocity.push_back(joint.max_velocity);
    max_acceleration.push_back(kin::accelerationLimit(joint));
  }
  out += "    lower: " + numberList(lower) + "\n";
  out += "    upper: " + numberList(upper) + "\n";
  out += "    max_velocity: " + numberList(max_velocity) + "\n";
  out += "    max_acceleration: " + numberList(max_acceleration) + "\n";
  out += "    attached_links:" + std::string(arm.attached_links.empty() ? " []" : "") + "\n";
  for (const auto& link : arm.attached_links)
    out += "      - {link: " + yamlString(link.link) + ", frame: " + std::to_string(link.frame) +
           ", offset: " + poseText(rpys, link.offset) + "}\n";
  out += "    spheres:" + std::string(arm.spheres.empty() ? " []" : "") + "\n";
  for (const auto& sphere : arm.spheres)
    out += "      - {link: " + yamlString(sphere.link) + ", frame: " + std::to_string(sphere.frame) +
           ", center: " + yamlVector(sphere.center) + ", radius: " + formatDouble(sphere.radius) +
           ", margin: " + formatDouble(sphere.margin) + "}\n";
}

const char* boolText(bool value) { return value ? "true" : "false"; }

// Whether to write controller.yield_arm. The reader wants it to name an arm, and the
// default ("right") names none on a robot without a right arm (a single arm called "arm"):
// written, it would make the file unreadable. Left out only then, which reads back as the
// same default; any other value is written, so that writeControlYaml's validation rejects
// a bad one.
bool yieldArmToWrite(const ControlModel& model) {
  const std::string& arm = model.controller.yield_arm;
  if (arm != ControllerParameters{}.yield_arm) return true;
  for (const auto& candidate : model.arms)
    if (candidate.name == arm) return true;
  return false;
}

}  // namespace

std::string toControlYamlText(const ControlDocument& model) {
  const std::vector<RpyAsRead>& rpys = model.rpy_as_read;
  std::string out;
  out += "# sphereguard control points (docs/control_points.md): the runtime controller's model of one robot.\n";
  out += "format: " + std::string(kFormatName) + "\n";
  out += "version: " + std::to_string(kFormatVersion) + "\n";
  out += "robot: " + yamlString(model.robot_name) + "\n";
  out += "urdf: " + yamlString(model.urdf) + "\n";
  if (!model.robot_config.empty()) out += "robot_config: " + yamlString(model.robot_config) + "\n";
  if (!model.package_dirs.empty()) {
    out += "package_dirs:\n";
    for (const auto& [package, dir] : model.package_dirs) out += "  " + yamlString(package) + ": " + yamlString(dir) + "\n";
  }
  out += "source_hash: " + yamlString(model.source_hash) + "\n";
  out += "source_files:" + std::string(model.source_files.empty() ? " []" : "") + "\n";
  for (const auto& file : model.source_files) out += "  - " + yamlString(file) + "\n";
  out += "geometry: " + yamlString(model.geometry) + "\n";
  out += "arms:\n";
  for (const auto& arm : model.arms) writeArm(out, arm, model.rpy_as_read, model.axes_as_read);

  out += "body:\n";
  out += "  links:" + std::string(model.body_links.empty() ? " []" : "") + "\n";
  for (const auto& link : model.body_links)
    out += "    - {link: " + yamlString(link.link) + ", pose: " + poseText(rpys, link.pose) + "}\n";
  out += "  spheres:" + std::string(model.body.empty() ? " []" : "") + "\n";
  for (const auto& sphere : model.body)
    out += "    - {link: " + yamlString(sphere.link) + ", center: " + yamlVector(sphere.center) +
           ", radius: " + formatDouble(sphere.radius) + ", margin: " + formatDouble(sphere.margin) + "}\n";

  out += "ignored_pairs:" + std::string(model.ignored_pairs.empty() ? " []" : "") + "\n";
  for (const auto& pair : model.ignored_pairs)
    out += "  - {link_a: " + yamlString(pair.link_a) + ", link_b: " + yamlString(pair.link_b) +
           ", reason: " + yamlString(pair.reason) + "}\n";

  const ControllerParameters& c = model.controller;
  out += "controller:\n";
  out += "  rate_hz: " + formatDouble(c.rate_hz) + "\n";
  out += "  v_max: " + formatDouble(c.v_max) + "\n";
  out += "  alpha: " + formatDouble(c.alpha) + "\n";
  out += "  rho: " + formatDouble(c.rho) + "\n";
  out += "  damping: " + formatDouble(c.damping) + "\n";
  out += "  mode: " + std::string(controllerModeName(c.mode)) + "\n";
  out += "  beta_guard: " + formatDouble(c.beta_guard) + "\n";
  out += "  guard_clearance: " + formatDouble(c.guard_clearance) + "\n";
  out += "  nullspace: " + std::string(boolText(c.nullspace)) + "\n";
  out += "  all_active_pairs: " + std::string(boolText(c.all_active_pairs)) + "\n";
  out += "  intra_arm_pairs: " + std::string(boolText(c.intra_arm_pairs)) + "\n";
  // Unset means "by mode" (ControllerParameters::bodyPairsOn), which a written value would
  // freeze: only an explicit choice is written.
  if (c.body_pairs) out += "  body_pairs: " + std::string(boolText(*c.body_pairs)) + "\n";
  out += "  yielding: " + std::string(boolText(c.yielding)) + "\n";
  out += "  yield_rule: " + std::string(yieldRuleName(c.yield_rule)) + "\n";
  if (yieldArmToWrite(model)) out += "  yield_arm: " + yamlString(c.yield_arm) + "\n";
  out += "  yield_after: " + formatDouble(c.yield_after) + "\n";
  out += "  yield_speed: " + formatDouble(c.yield_speed) + "\n";

  out += "metrics:" + std::string(model.metrics.empty() ? " []" : "") + "\n";
  for (const auto& m : model.metrics)
    out += "  - {link: " + yamlString(m.link) + ", n: " + std::to_string(m.n) +
           ", surface_coverage: " + formatDouble(m.surface_coverage) + ", gap_max: " + formatDouble(m.gap_max) +
           ", gap_p95: " + formatDouble(m.gap_p95) + ", volume_ratio: " + formatDouble(m.volume_ratio) +
           ", excess_ratio: " + formatDouble(m.excess_ratio) + ", protrusion_max: " + formatDouble(m.protrusion_max) +
           ", fit_seconds: " + formatDouble(m.fit_seconds) + ", certified_gap_bound: " + formatDouble(m.certified_gap_bound) +
           ", certification_growth: " + formatDouble(m.certification_growth) + "}\n";
  return out;
}

void writeControlYaml(const std::filesystem::path& path, const ControlDocument& model) {
  const std::string text = toControlYamlText(model);
  // Never write a file our own reader would reject: validate the exact bytes first.
  parseControlDocument(text, path.string() + " (model being written)");
  writeFileAtomically(path, text);
}

}  // namespace sg::config
