#include "sphereguard/robot/robot_config.h"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <set>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/controller_parameters_yaml.h"

namespace sg::robot {

const char* fitMethodName(FitMethod method) {
  return method == FitMethod::Cylinder ? "cylinder" : "optimized";
}

FitMethod parseFitMethod(const std::string& name) {
  if (name == "optimized") return FitMethod::Optimized;
  if (name == "cylinder") return FitMethod::Cylinder;
  throw Error(ErrorKind::Usage, "--method", name, "unknown fit method (expected optimized or cylinder)");
}

const char* fitObjectiveName(FitObjective objective) {
  switch (objective) {
    case FitObjective::Volume: return "volume";
    case FitObjective::Protrusion: return "protrusion";
    case FitObjective::Balanced: return "balanced";
  }
  return "?";
}

FitObjective parseFitObjective(const std::string& name) {
  for (const FitObjective o : {FitObjective::Volume, FitObjective::Protrusion, FitObjective::Balanced})
    if (name == fitObjectiveName(o)) return o;
  throw Error(ErrorKind::Usage, "--objective", name, "unknown fit objective (expected volume, protrusion or balanced)");
}

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(ErrorKind::RobotConfig, file_, key, what);
  }

  void requireMap(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(key, "must be a mapping (key: value)");
  }

  // Rejects keys not in `allowed`, naming the first unknown one and what is allowed.
  void allowOnly(const YAML::Node& map, const std::string& prefix, const std::set<std::string>& allowed) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(prefix + key, "unknown key (allowed here: " + list + ")");
      }
    }
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(key, "must be a non-empty string");
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "must be a number");
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a number, not '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) fail(key, "must be finite");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (!(value > 0)) fail(key, "must be > 0");
    return value;
  }

  double nonNegative(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value < 0) fail(key, "must be >= 0");
    return value;
  }

  int integer(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "must be an integer");
    try {
      return node.as<int>();
    } catch (const YAML::Exception&) {
      fail(key, "must be an integer, not '" + node.Scalar() + "'");
    }
  }

  int positiveInteger(const YAML::Node& node, const std::string& key) const {
    const int value = integer(node, key);
    if (value < 1) fail(key, "must be a positive integer");
    return value;
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "must be true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "must be true or false, not '" + node.Scalar() + "'");
    }
  }

  std::vector<std::string> stringList(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "must be a list of link names, e.g. [a, b]");
    std::vector<std::string> out;
    for (size_t i = 0; i < node.size(); ++i) out.push_back(string(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

 private:
  std::string file_;
};

std::string emitYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

std::vector<ArmSpec> parseArms(const Reader& r, const YAML::Node& arms) {
  if (!arms) r.fail("arms", "missing: name each arm with its base and tip link, e.g. arms: {left: {base: torso, tip: left_hand}}");
  r.requireMap(arms, "arms");
  if (arms.size() == 0) r.fail("arms", "must name at least one arm");
  std::vector<ArmSpec> specs;
  for (const auto& entry : arms) {
    ArmSpec arm;
    arm.name = entry.first.as<std::string>();
    const std::string key = "arms." + arm.name;
    r.requireMap(entry.second, key);
    r.allowOnly(entry.second, key + ".", {"base", "tip", "tool"});
    if (!entry.second["base"]) r.fail(key + ".base", "missing (the link the arm is mounted on)");
    if (!entry.second["tip"]) r.fail(key + ".tip", "missing (the arm's last link)");
    arm.base = r.string(entry.second["base"], key + ".base");
    arm.tip = r.string(entry.second["tip"], key + ".tip");
    if (entry.second["tool"]) arm.tool = r.string(entry.second["tool"], key + ".tool");
    specs.push_back(std::move(arm));
  }
  return specs;
}

// The `fit:` section (`arm_count`: mirroring needs two arms).
FitSettings parseFitSettings(const Reader& r, const YAML::Node& fit, size_t arm_count) {
  r.requireMap(fit, "fit");
  r.allowOnly(fit, "fit.",
              {"method", "objective", "max_protrusion", "spheres_per_arm", "spheres_per_link", "spheres_total", "tolerance", "link_spheres", "links",
               "mirror", "seed"});
  FitSettings f;
  if (fit["method"]) {
    const std::string m = r.string(fit["method"], "fit.method");
    if (m != "optimized" && m != "cylinder") r.fail("fit.method", "must be 'optimized' or 'cylinder', not '" + m + "'");
    f.method = m == "optimized" ? FitMethod::Optimized : FitMethod::Cylinder;
  }
  if (fit["objective"]) {
    const std::string o = r.string(fit["objective"], "fit.objective");
    if (o != "volume" && o != "protrusion" && o != "balanced")
      r.fail("fit.objective", "must be 'volume', 'protrusion' or 'balanced', not '" + o + "'");
    f.objective = parseFitObjective(o);
  }
  if (fit["max_protrusion"]) f.max_protrusion = r.positive(fit["max_protrusion"], "fit.max_protrusion");
  int budgets = 0;
  if (fit["spheres_per_arm"]) f.spheres_per_arm = r.positiveInteger(fit["spheres_per_arm"], "fit.spheres_per_arm"), ++budgets;
  if (fit["spheres_per_link"]) f.spheres_per_link = r.positiveInteger(fit["spheres_per_link"], "fit.spheres_per_link"), ++budgets;
  if (fit["spheres_total"]) f.spheres_total = r.positiveInteger(fit["spheres_total"], "fit.spheres_total"), ++budgets;
  if (fit["tolerance"]) f.tolerance = r.positive(fit["tolerance"], "fit.tolerance"), ++budgets;
  if (budgets > 1)
    r.fail("fit", "give at most one of spheres_per_arm, spheres_per_link, spheres_total, tolerance (use link_spheres for exceptions)");
  if (const YAML::Node ls = fit["link_spheres"]) {
    r.requireMap(ls, "fit.link_spheres");
    for (const auto& entry : ls) {
      const std::string link = entry.first.as<std::string>();
      f.link_spheres[link] = r.positiveInteger(entry.second, "fit.link_spheres." + link);
    }
  }
  if (fit["links"]) f.links = r.stringList(fit["links"], "fit.links");
  if (fit["mirror"]) f.mirror = r.boolean(fit["mirror"], "fit.mirror");
  if (fit["seed"]) f.seed = r.integer(fit["seed"], "fit.seed");
  if (f.mirror && arm_count != 2) r.fail("fit.mirror", "needs exactly two arms");
  return f;
}

}  // namespace

const ArmSpec* RobotConfig::findArm(const std::string& name) const {
  for (const auto& arm : arms)
    if (arm.name == name) return &arm;
  return nullptr;
}

RobotConfig parseRobotConfig(const std::string& yaml, const std::filesystem::path& file) {
  const Reader r(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    r.fail("line " + std::to_string(e.mark.line + 1), "invalid YAML: " + e.msg);
  }
  r.requireMap(root, "(top level)");
  r.allowOnly(root, "",
              {"robot", "urdf", "geometry", "arms", "body_links", "exclude_links", "repulsion_threshold", "margin", "link_margins",
               "acceleration_limits", "fit", "controller", "simulation", "tuning"});

  RobotConfig config;
  config.file = file;
  if (root["robot"]) config.robot = r.string(root["robot"], "robot");
  if (root["urdf"]) {
    std::filesystem::path urdf = r.string(root["urdf"], "urdf");
    if (urdf.is_relative()) urdf = file.parent_path() / urdf;
    config.urdf = urdf.lexically_normal();
  }
  if (root["geometry"]) {
    const std::string g = r.string(root["geometry"], "geometry");
    if (g != "collision" && g != "visual") r.fail("geometry", "must be 'collision' or 'visual', not '" + g + "'");
    config.geometry = g == "collision" ? GeometryKind::Collision : GeometryKind::Visual;
  }

  config.arms = parseArms(r, root["arms"]);

  if (root["body_links"]) config.body_links = r.stringList(root["body_links"], "body_links");
  if (root["exclude_links"]) config.exclude_links = r.stringList(root["exclude_links"], "exclude_links");
  for (const auto& link : config.exclude_links)
    if (std::find(config.body_links.begin(), config.body_links.end(), link) != config.body_links.end())
      r.fail("exclude_links", "'" + link + "' is also in body_links: fit it or exclude it, not both");
  if (root["repulsion_threshold"]) config.repulsion_threshold = r.positive(root["repulsion_threshold"], "repulsion_threshold");
  if (root["margin"]) config.margin = r.nonNegative(root["margin"], "margin");
  if (const YAML::Node margins = root["link_margins"]) {
    r.requireMap(margins, "link_margins");
    for (const auto& entry : margins) {
      const std::string link = entry.first.as<std::string>();
      config.link_margins[link] = r.nonNegative(entry.second, "link_margins." + link);
    }
  }

  if (const YAML::Node limits = root["acceleration_limits"]) {
    if (limits.IsMap()) {
      for (const auto& entry : limits) {
        const std::string joint = entry.first.as<std::string>();
        config.joint_accelerations[joint] = r.positive(entry.second, "acceleration_limits." + joint);
      }
    } else {
      config.acceleration_limit = r.positive(limits, "acceleration_limits");
    }
  }

  if (const YAML::Node fit = root["fit"]) config.fit = parseFitSettings(r, fit, config.arms.size());

  // The control-point YAML's reader, with this file's error class and message form.
  const config::strict::Source controller_source{file.string(), ErrorKind::RobotConfig, false};
  config::ControllerYamlContext controller_context;
  controller_context.rho_key = false;
  for (const auto& arm : config.arms) controller_context.arm_names.push_back(arm.name);
  if (const YAML::Node c = root["controller"]) {
    config.controller = config::readControllerParameters(controller_source, c, "controller", controller_context);
    config.intra_arm_pairs_given = c.IsMap() && c["intra_arm_pairs"];
  }
  config.controller.rho = config.repulsion_threshold;

  if (const YAML::Node s = root["simulation"]) {
    r.requireMap(s, "simulation");
    config.simulation_yaml = emitYaml(s);
  }
  if (const YAML::Node t = root["tuning"]) {
    r.requireMap(t, "tuning");
    config.tuning_yaml = emitYaml(t);
  }
  return config;
}

RobotConfig loadRobotConfig(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  return parseRobotConfig(text, path);
}

void checkRobotConfigAgainst(const RobotConfig& config, const RobotModel& model) {
  const Reader r(config.file.string());
  auto requireLink = [&](const std::string& link, const std::string& key) {
    if (!model.findLink(link)) r.fail(key, "no link '" + link + "' in " + model.urdfPath().string());
  };
  // An arm that does not build is its own kind of error (exit code Arm, not RobotConfig),
  // still named by the config file and key.
  const std::string file = config.file.string();
  for (const auto& arm : config.arms) {
    const std::string key = "arms." + arm.name;
    const std::pair<const std::string*, const char*> parts[] = {{&arm.base, ".base"}, {&arm.tip, ".tip"}, {&arm.tool, ".tool"}};
    for (const auto& [link, part] : parts)
      if (!link->empty() && !model.findLink(*link))
        throw Error(ErrorKind::Arm, file, key + part, "no link '" + *link + "' in " + model.urdfPath().string());
    try {
      (void)model.chain(arm.base, arm.tip, arm.tool);
    } catch (const Error& e) {
      throw Error(ErrorKind::Arm, file, key, e.what());
    }
  }
  for (size_t i = 0; i < config.body_links.size(); ++i) requireLink(config.body_links[i], "body_links[" + std::to_string(i) + "]");
  for (size_t i = 0; i < config.exclude_links.size(); ++i)
    requireLink(config.exclude_links[i], "exclude_links[" + std::to_string(i) + "]");
  for (const auto& [link, margin] : config.link_margins) requireLink(link, "link_margins." + link);
  for (const auto& [link, n] : config.fit.link_spheres) requireLink(link, "fit.link_spheres." + link);
  for (const auto& [joint, limit] : config.joint_accelerations) {
    bool in_arm = false;
    for (const auto& arm : config.arms) {
      const kin::Chain chain = model.chain(arm.base, arm.tip, arm.tool);  // the loop must not outlive it
      for (const auto& chain_joint : chain.joints()) in_arm |= chain_joint.name == joint;
    }
    if (!in_arm) r.fail("acceleration_limits." + joint, "no movable joint '" + joint + "' in any arm");
  }
  for (size_t i = 0; i < config.fit.links.size(); ++i) requireLink(config.fit.links[i], "fit.links[" + std::to_string(i) + "]");
}

}  // namespace sg::robot
