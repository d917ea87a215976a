#include "sphereguard/robot/urdf_reader.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"

namespace sg::robot {

namespace {

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }
std::string lineOf(const tinyxml2::XMLElement* e) { return " (line " + std::to_string(e->GetLineNum()) + ")"; }

// What the structural pass learns: enough to order the tree and to name offenders.
struct XmlTree {
  std::vector<std::string> link_names;                       // document order
  std::map<std::string, int> link_line;
  std::map<std::string, std::string> parent_joint_of_link;  // child link → joint
  std::map<std::string, std::vector<std::string>> child_joints_of_link;  // document order
  std::map<std::string, int> joint_file_order;
  std::map<std::string, std::string> child_of_joint;
  std::string root;
  // Per link, its <collision> and <visual> elements as the file has them, and what is wrong
  // with each one's <origin> ("" = nothing): urdfdom drops elements it cannot parse.
  struct GeometryXml {
    int line = 0;
    std::string problem;
  };
  std::map<std::string, std::vector<GeometryXml>> collisions, visuals;
};

// "" when `text` (an <origin> xyz or rpy) is three finite numbers, else what is wrong.
std::string tripleProblem(const char* attribute, const char* text) {
  if (text == nullptr) return "";
  std::istringstream in(text);
  std::string token;
  int count = 0;
  while (in >> token) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') return std::string(attribute) + " '" + text + "' is not three numbers";
    if (!std::isfinite(value)) return std::string(attribute) + " '" + text + "' is not finite (NaN or inf)";
    ++count;
  }
  if (count != 3) return std::string(attribute) + " '" + text + "' is not three numbers";
  return "";
}

std::vector<XmlTree::GeometryXml> geometryXml(const tinyxml2::XMLElement* link, const char* kind) {
  std::vector<XmlTree::GeometryXml> out;
  for (const auto* e = link->FirstChildElement(kind); e != nullptr; e = e->NextSiblingElement(kind)) {
    XmlTree::GeometryXml g;
    g.line = e->GetLineNum();
    if (const auto* origin = e->FirstChildElement("origin")) {
      g.problem = tripleProblem("origin xyz", origin->Attribute("xyz"));
      if (g.problem.empty()) g.problem = tripleProblem("origin rpy", origin->Attribute("rpy"));
    }
    if (g.problem.empty() && e->FirstChildElement("geometry") == nullptr) g.problem = "has no <geometry>";
    out.push_back(std::move(g));
  }
  return out;
}

XmlTree checkStructure(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw Error(ErrorKind::Urdf, file, "line " + std::to_string(doc.ErrorLineNum()),
                std::string("malformed XML: ") + doc.ErrorName() + (doc.ErrorStr() ? std::string(": ") + doc.ErrorStr() : ""));
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot")
    throw Error(ErrorKind::Urdf, file, robot ? std::string("<") + robot->Name() + ">" + lineOf(robot) : "document",
                "the root element must be <robot>");

  XmlTree tree;
  for (const auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr || *name == '\0') throw Error(ErrorKind::Urdf, file, "<link>" + lineOf(e), "has no name");
    if (tree.link_line.count(name))
      throw Error(ErrorKind::Urdf, file, "link " + inQuotes(name) + lineOf(e),
                  "defined twice (first on line " + std::to_string(tree.link_line[name]) + ")");
    tree.link_names.push_back(name);
    tree.link_line[name] = e->GetLineNum();
    tree.collisions[name] = geometryXml(e, "collision");
    tree.visuals[name] = geometryXml(e, "visual");
  }
  if (tree.link_names.empty()) throw Error(ErrorKind::Urdf, file, "robot", "has no links");

  std::set<std::string> joint_names;
  for (const auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
    const int file_order = static_cast<int>(tree.joint_file_order.size());
    if (const char* n = e->Attribute("name")) tree.joint_file_order.emplace(n, file_order);
    const char* name_attr = e->Attribute("name");
    if (name_attr == nullptr || *name_attr == '\0') throw Error(ErrorKind::Urdf, file, "<joint>" + lineOf(e), "has no name");
    const std::string name = name_attr;
    const std::string element = "joint " + inQuotes(name) + lineOf(e);
    if (!joint_names.insert(name).second) throw Error(ErrorKind::Urdf, file, element, "defined twice");
    auto linkAttr = [&](const char* tag) {
      const auto* t = e->FirstChildElement(tag);
      const char* link = t ? t->Attribute("link") : nullptr;
      if (link == nullptr || *link == '\0') throw Error(ErrorKind::Urdf, file, element, std::string("has no <") + tag + " link=...>");
      if (!tree.link_line.count(link))
        throw Error(ErrorKind::Urdf, file, element, std::string(tag) + " link " + inQuotes(link) + " is not defined");
      return std::string(link);
    };
    // urdfdom says this too, but without naming the joint's line.
    const char* type = e->Attribute("type");
    if ((type != nullptr && (std::string(type) == "revolute" || std::string(type) == "prismatic")) &&
        e->FirstChildElement("limit") == nullptr)
      throw Error(ErrorKind::Urdf, file, element, std::string("a ") + type + " joint needs <limit lower upper velocity effort>");
    const std::string parent = linkAttr("parent");
    const std::string child = linkAttr("child");
    if (parent == child) throw Error(ErrorKind::Urdf, file, element, "joins link " + inQuotes(child) + " to itself (joint loop)");
    if (auto it = tree.parent_joint_of_link.find(child); it != tree.parent_joint_of_link.end())
      throw Error(ErrorKind::Urdf, file, element,
                  "link " + inQuotes(child) + " already has parent joint " + inQuotes(it->second) +
                      ": a URDF is a tree, each link has one parent (joint loop)");
    tree.parent_joint_of_link[child] = name;
    tree.child_joints_of_link[parent].push_back(name);
    tree.child_of_joint[name] = child;
  }

  std::vector<std::string> roots;
  for (const auto& link : tree.link_names)
    if (!tree.parent_joint_of_link.count(link)) roots.push_back(link);
  if (roots.empty()) throw Error(ErrorKind::Urdf, file, "robot", "has no root link: every link has a parent (joint loop)");
  if (roots.size() > 1)
    throw Error(ErrorKind::Urdf, file, "link " + inQuotes(roots[1]) + " (line " + std::to_string(tree.link_line[roots[1]]) + ")",
                "is a second root link besides " + inQuotes(roots[0]) +
                    ": every link but one needs a parent joint (two roots)");
  tree.root = roots[0];

  // With one parent per link and one root, a link not reachable from the root sits on a loop.
  std::set<std::string> reached;
  std::function<void(const std::string&)> visit = [&](const std::string& link) {
    reached.insert(link);
    for (const auto& joint : tree.child_joints_of_link[link]) visit(tree.child_of_joint[joint]);
  };
  visit(tree.root);
  if (reached.size() != tree.link_names.size()) {
    std::string loop;
    for (const auto& link : tree.link_names)
      if (!reached.count(link)) loop += (loop.empty() ? "" : ", ") + inQuotes(link);
    throw Error(ErrorKind::Urdf, file, "joint " + inQuotes(tree.parent_joint_of_link[*std::find_if(
                                                      tree.link_names.begin(), tree.link_names.end(),
                                                      [&](const std::string& l) { return !reached.count(l); })]),
                "joint loop through links " + loop + " (not connected to root " + inQuotes(tree.root) + ")");
  }
  return tree;
}

// urdfdom reports through console_bridge; collect its errors for our message instead of
// letting it print to stderr. console_bridge's handler is process-global, hence the lock.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, std::string& errors) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    handler.errors += (handler.errors.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  errors = handler.errors;
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string formatLength(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

GeometryElement toElement(const urdf::Geometry* geometry, const urdf::Pose& origin, const std::string& file,
                          const std::string& element_name) {
  GeometryElement element;
  element.origin = toIsometry(origin);
  if (geometry == nullptr) throw Error(ErrorKind::Urdf, file, element_name, "has no <geometry>");
  switch (geometry->type) {
    case urdf::Geometry::MESH: {
      const auto* mesh = static_cast<const urdf::Mesh*>(geometry);
      element.shape = GeometryElement::Shape::Mesh;
      element.uri = mesh->filename;
      element.scale = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      break;
    }
    case urdf::Geometry::BOX: {
      const auto* box = static_cast<const urdf::Box*>(geometry);
      element.shape = GeometryElement::Shape::Box;
      element.box_size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      element.source = "box " + formatLength(box->dim.x) + "x" + formatLength(box->dim.y) + "x" + formatLength(box->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* cylinder = static_cast<const urdf::Cylinder*>(geometry);
      element.shape = GeometryElement::Shape::Cylinder;
      element.radius = cylinder->radius;
      element.length = cylinder->length;
      element.source = "cylinder r=" + formatLength(cylinder->radius) + " l=" + formatLength(cylinder->length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto* sphere = static_cast<const urdf::Sphere*>(geometry);
      element.shape = GeometryElement::Shape::Sphere;
      element.radius = sphere->radius;
      element.source = "sphere r=" + formatLength(sphere->radius);
      break;
    }
  }
  return element;
}

JointKind toJointKind(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return JointKind::Revolute;
    case urdf::Joint::CONTINUOUS: return JointKind::Continuous;
    case urdf::Joint::PRISMATIC: return JointKind::Prismatic;
    case urdf::Joint::FIXED: return JointKind::Fixed;
    default: return JointKind::Other;
  }
}

}  // namespace

UrdfDescription parseUrdf(const std::string& xml, const std::string& file) {
  const XmlTree tree = checkStructure(xml, file);
  std::string urdfdom_errors;
  const auto model = parseWithUrdfdom(xml, urdfdom_errors);
  if (!model) throw Error(ErrorKind::Urdf, file, "urdf", urdfdom_errors.empty() ? "urdfdom rejected the file" : urdfdom_errors);

  UrdfDescription out;
  out.robot_name = model->getName();
  out.root_link = tree.root;
  std::function<void(const std::string&)> add = [&](const std::string& link_name) {
    const auto urdf_link = model->getLink(link_name);
    if (!urdf_link) throw Error(ErrorKind::Urdf, file, "link " + inQuotes(link_name), "missing from urdfdom's model");
    Link link;
    link.name = link_name;
    if (auto it = tree.parent_joint_of_link.find(link_name); it != tree.parent_joint_of_link.end()) link.parent_joint = it->second;
    if (auto it = tree.child_joints_of_link.find(link_name); it != tree.child_joints_of_link.end()) link.child_joints = it->second;
    // The file's elements in order: a broken one becomes an element with only its error
    // (the fit refuses it by name); the others take urdfdom's elements in turn.
    auto addElements = [&](const auto& parsed, const std::vector<XmlTree::GeometryXml>& xml, const char* kind,
                           LinkGeometry& geometry) {
      // urdfdom either read every element (a bad origin then parsed as NaN) or gave up on
      // some: only in the first case does a broken element use up one of urdfdom's.
      const bool urdfdom_read_all = parsed.size() == xml.size();
      size_t next = 0;
      for (size_t i = 0; i < xml.size(); ++i) {
        const std::string element_name =
            "link " + inQuotes(link_name) + " " + kind + "[" + std::to_string(i) + "] (line " + std::to_string(xml[i].line) + ")";
        const bool dropped = !xml[i].problem.empty() || next >= parsed.size();
        if (dropped) {
          GeometryElement broken;
          broken.error = file + ": " + element_name + ": " +
                         (xml[i].problem.empty() ? "urdfdom could not read it" + (urdfdom_errors.empty() ? "" : " (" + urdfdom_errors + ")")
                                                 : xml[i].problem);
          geometry.elements.push_back(std::move(broken));
          if (urdfdom_read_all) ++next;
          continue;
        }
        const auto& g = parsed[next++];
        geometry.elements.push_back(toElement(g->geometry.get(), g->origin, file, element_name));
        if (!geometry.elements.back().origin.matrix().allFinite())
          geometry.elements.back().error = file + ": " + element_name + ": origin is not finite (NaN or inf)";
      }
    };
    addElements(urdf_link->collision_array, tree.collisions.at(link_name), "collision", link.collision);
    addElements(urdf_link->visual_array, tree.visuals.at(link_name), "visual", link.visual);
    out.links.push_back(std::move(link));
    for (const auto& joint_name : tree.child_joints_of_link.count(link_name) ? tree.child_joints_of_link.at(link_name)
                                                                                : std::vector<std::string>{}) {
      const auto urdf_joint = model->getJoint(joint_name);
      // urdfdom reads the XML with its own parser; where it understands a name differently
      // (an entity, a stray '&'), its model no longer matches the structure checked above.
      if (!urdf_joint || urdf_joint->parent_link_name != link_name ||
          urdf_joint->child_link_name != tree.child_of_joint.at(joint_name))
        throw Error(ErrorKind::Urdf, file, "joint " + inQuotes(joint_name),
                    "urdfdom reads this joint differently (check the names for '&', '<' or entities)");
      Joint joint;
      joint.name = joint_name;
      joint.file_order = tree.joint_file_order.at(joint_name);
      joint.kind = toJointKind(urdf_joint->type);
      if (urdf_joint->mimic) joint.mimic = urdf_joint->mimic->joint_name;
      joint.parent_link = urdf_joint->parent_link_name;
      joint.child_link = urdf_joint->child_link_name;
      joint.origin = toIsometry(urdf_joint->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(urdf_joint->axis.x, urdf_joint->axis.y, urdf_joint->axis.z);
      const std::string element = "joint " + inQuotes(joint_name);
      if (joint.movable()) {
        if (!joint.axis.allFinite() || joint.axis.norm() < 1e-12)
          throw Error(ErrorKind::Urdf, file, element, "has a zero axis");
        joint.axis.normalize();
      }
      if (urdf_joint->limits) {
        joint.lower = urdf_joint->limits->lower;
        joint.upper = urdf_joint->limits->upper;
        joint.max_velocity = urdf_joint->limits->velocity;
        joint.max_effort = urdf_joint->limits->effort;
      } else if (joint.kind == JointKind::Revolute || joint.kind == JointKind::Prismatic) {
        throw Error(ErrorKind::Urdf, file, element, "a revolute or prismatic joint needs <limit>");
      }
      if (joint.kind == JointKind::Continuous) {
        joint.lower = -std::numeric_limits<double>::infinity();
        joint.upper = std::numeric_limits<double>::infinity();
      } else if (joint.movable() && joint.lower > joint.upper) {
        throw Error(ErrorKind::Urdf, file, element, "lower limit " + formatLength(joint.lower) + " > upper limit " + formatLength(joint.upper));
      }
      out.joints.push_back(std::move(joint));
      add(tree.child_of_joint.at(joint_name));
    }
  };
  add(tree.root);
  return out;
}

UrdfDescription readUrdf(const std::filesystem::path& file) {
  const std::string xml = readFile(file);
  return parseUrdf(xml, file.string());
}

}  // namespace sg::robot
