#include "sphereguard/robot/robot_inspection.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>

#include "sphereguard/robot/arm_naming.h"

namespace sg::robot {

namespace {

const char* jointKindName(JointKind kind) {
  switch (kind) {
    case JointKind::Revolute: return "revolute";
    case JointKind::Continuous: return "continuous";
    case JointKind::Prismatic: return "prismatic";
    case JointKind::Fixed: return "fixed";
    case JointKind::Other: return "floating/planar";
  }
  return "?";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// Volumes span 1e-9 m³ (a 1 mm sphere) to 0.1 m³ (a pedestal): significant digits, not decimals.
std::string significant(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string limitText(const Joint& joint) {
  if (joint.kind == JointKind::Continuous) return " [unlimited]";
  if (joint.kind == JointKind::Revolute || joint.kind == JointKind::Prismatic)
    return " [" + fixed(joint.lower, 3) + ", " + fixed(joint.upper, 3) + (joint.kind == JointKind::Prismatic ? "] m" : "] rad");
  return "";
}

}  // namespace

RobotInspection inspectRobot(const RobotModel& model, GeometryKind geometry, const RobotConfig* config) {
  RobotInspection out;
  out.geometry = geometry;
  std::vector<ArmSpec> specs;
  std::vector<std::string> evidence;
  if (config != nullptr) {
    checkRobotConfigAgainst(*config, model);
    specs = config->arms;
  } else {
    out.arms_proposed = true;
    for (const auto& arm : proposeNamedArms(model)) {
      specs.push_back(arm.spec);
      evidence.push_back(arm.evidence);
    }
  }
  for (const auto& spec : specs) {
    ArmSummary arm;
    arm.spec = spec;
    const kin::Chain chain = model.chain(spec.base, spec.tip, spec.tool);
    arm.dof = chain.dof();
    for (const auto& j : chain.joints()) arm.joints.push_back(j.name);
    if (out.arms.size() < evidence.size()) arm.evidence = evidence[out.arms.size()];
    out.arms.push_back(std::move(arm));
  }

  for (const Link& link : model.links()) {
    for (const auto kind : {GeometryKind::Collision, GeometryKind::Visual})
      for (const auto& element : link.geometry(kind).elements)
        if (!element.error.empty()) out.errors.push_back(element.error);
    const LinkGeometry& g = link.geometry(geometry);
    if (g.elements.empty()) continue;
    LinkGeometrySummary summary;
    summary.link = link.name;
    summary.elements = static_cast<int>(g.elements.size());
    for (const auto& element : g.elements)
      if (element.error.empty()) summary.sources.push_back(element.source);
    summary.triangles = static_cast<int>(g.merged.triangles.size());
    summary.topology = analyzeTopology(g.merged);
    summary.bounds = g.merged.bounds();
    out.total_triangles += summary.triangles;
    out.links.push_back(std::move(summary));
  }
  return out;
}

std::string formatKinematicTree(const RobotModel& model) {
  std::ostringstream s;
  std::function<void(const Link&, int)> print = [&](const Link& link, int depth) {
    for (const auto& joint_name : link.child_joints) {
      const Joint& joint = *model.findJoint(joint_name);
      s << std::string(static_cast<size_t>(depth) * 2 + 2, ' ') << "└ " << joint.name << " (" << jointKindName(joint.kind)
        << limitText(joint) << ") → " << joint.child_link << "\n";
      print(model.link(joint.child_link), depth + 1);
    }
  };
  s << "  " << model.rootLink() << " (root)\n";
  print(model.link(model.rootLink()), 0);
  return s.str();
}

std::string formatInspection(const RobotModel& model, const RobotInspection& inspection) {
  std::ostringstream s;
  int movable = 0;
  for (const auto& j : model.joints()) movable += j.movable() ? 1 : 0;
  s << "Robot '" << model.name() << "' from " << model.urdfPath().string() << ": " << model.links().size() << " links, "
    << model.joints().size() << " joints (" << movable << " movable)\n\n";
  s << "Kinematic tree:\n" << formatKinematicTree(model) << "\n";

  s << "Arms" << (inspection.arms_proposed ? " (no --config given: proposed automatically, chains of >= 6 movable joints)" : " (from config)")
    << ":\n";
  if (inspection.arms.empty()) s << "  none found\n";
  for (const auto& arm : inspection.arms) {
    s << "  " << arm.spec.name << ": " << arm.spec.base << " → " << arm.spec.tip;
    if (!arm.spec.tool.empty()) s << " (tool " << arm.spec.tool << ")";
    s << ", " << arm.dof << " joints:";
    for (const auto& j : arm.joints) s << " " << j;
    s << "\n";
    if (!arm.evidence.empty()) s << "    named " << arm.spec.name << ": " << arm.evidence << "\n";
  }

  s << "\nLink geometry (" << geometryKindName(inspection.geometry) << ", link frame, metres):\n";
  s << "  " << std::left << std::setw(28) << "link" << std::right << std::setw(8) << "elems" << std::setw(10) << "triangles"
    << std::setw(8) << "closed" << std::setw(14) << "volume [m3]" << "  bounding box min .. max\n";
  for (const auto& link : inspection.links) {
    const bool closed = link.topology.closed();
    s << "  " << std::left << std::setw(28) << link.link << std::right << std::setw(8)
      << (std::to_string(link.sources.size()) + "/" + std::to_string(link.elements)) << std::setw(10) << link.triangles
      << std::setw(8) << (link.triangles == 0 ? "-" : closed ? "yes" : "no") << std::setw(14)
      << (link.triangles == 0 ? std::string("-") : closed ? significant(link.topology.signed_volume, 4) : std::string("open"));
    if (!link.bounds.isEmpty()) {
      const auto& lo = link.bounds.min();
      const auto& hi = link.bounds.max();
      s << "  (" << fixed(lo.x(), 3) << ", " << fixed(lo.y(), 3) << ", " << fixed(lo.z(), 3) << ") .. (" << fixed(hi.x(), 3) << ", "
        << fixed(hi.y(), 3) << ", " << fixed(hi.z(), 3) << ")";
    }
    s << "\n";
    for (const auto& source : link.sources) s << "      " << source << "\n";
    if (link.triangles > 0 && !closed)
      s << "      open: " << link.topology.boundary_edges << " boundary, " << link.topology.non_manifold_edges
        << " non-manifold, " << link.topology.misoriented_edges << " misoriented edges\n";
    if (!link.solid_note.empty()) s << "      fit: " << link.solid_note << "\n";
  }
  s << "  total: " << inspection.total_triangles << " triangles\n";

  if (!inspection.errors.empty()) {
    s << "\nNot loaded (" << inspection.errors.size() << "):\n";
    for (const auto& e : inspection.errors) s << "  " << e << "\n";
  }
  return s.str();
}

}  // namespace sg::robot
