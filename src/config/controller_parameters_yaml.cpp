#include "sphereguard/config/controller_parameters_yaml.h"

#include <algorithm>

#include "sphereguard/config/control_yaml.h"

namespace sg::config {

bool parseControllerMode(std::string_view name, ControllerMode& mode) {
  for (auto candidate : {ControllerMode::Paper, ControllerMode::Guarded})
    if (name == controllerModeName(candidate)) {
      mode = candidate;
      return true;
    }
  return false;
}

bool parseYieldRule(std::string_view name, YieldRule& rule) {
  for (auto candidate : {YieldRule::Priority, YieldRule::NearerTarget, YieldRule::FreesSooner})
    if (name == yieldRuleName(candidate)) {
      rule = candidate;
      return true;
    }
  return false;
}

namespace {

using strict::fail;

std::vector<std::string> allowedKeys(const ControllerYamlContext& context) {
  std::vector<std::string> keys{"rate_hz", "v_max", "alpha"};
  if (context.rho_key) keys.push_back("rho");
  for (const char* key : {"damping", "mode", "beta_guard", "guard_clearance", "nullspace", "null_space_repulsion",
                          "all_active_pairs", "intra_arm_pairs", "body_pairs", "yielding", "yield_rule", "yield_arm",
                          "yield_after", "yield_speed"})
    keys.push_back(key);
  return keys;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

ControllerParameters readControllerParameters(const strict::Source& source, const YAML::Node& node,
                                              const std::string& path, const ControllerYamlContext& context) {
  // `rho` where it is not a key is most likely meant as the threshold: say where that goes
  // rather than only listing the keys.
  if (!context.rho_key && node.IsMap())
    if (const YAML::Node rho = node["rho"])
      fail(source, rho.Mark(), strict::childPath(path, "rho"),
           "not a key here: the repulsion threshold is the top-level repulsion_threshold");
  const strict::MapView map(source, node, path, allowedKeys(context));
  ControllerParameters c;
  auto positiveKey = [&](const char* key, double& value) {
    if (auto n = map.optional(key)) value = strict::positive(source, *n, map.child(key));
  };
  auto boolKey = [&](const char* key, bool& value) {
    if (auto n = map.optional(key)) value = strict::boolean(source, *n, map.child(key));
  };
  positiveKey("rate_hz", c.rate_hz);
  positiveKey("v_max", c.v_max);
  positiveKey("alpha", c.alpha);
  if (context.rho_key) positiveKey("rho", c.rho);
  if (auto n = map.optional("damping")) c.damping = strict::nonNegative(source, *n, map.child("damping"));
  if (auto n = map.optional("mode")) {
    const std::string mode = strict::string(source, *n, map.child("mode"));
    if (!parseControllerMode(mode, c.mode))
      fail(source, n->Mark(), map.child("mode"), "unknown controller mode '" + mode + "' (expected paper or guarded)");
  }
  if (auto n = map.optional("beta_guard")) {
    c.beta_guard = strict::finite(source, *n, map.child("beta_guard"));
    if (c.beta_guard <= 0 || c.beta_guard > 1)
      fail(source, n->Mark(), map.child("beta_guard"), "must be in (0, 1], got " + n->Scalar());
  }
  if (auto n = map.optional("guard_clearance"))
    c.guard_clearance = strict::nonNegative(source, *n, map.child("guard_clearance"));

  // Files written before the rename say null_space_repulsion; both at once would leave the
  // reader to pick one of two possibly different values.
  const auto nullspace = map.optional("nullspace");
  const auto old_nullspace = map.optional("null_space_repulsion");
  if (nullspace && old_nullspace)
    fail(source, old_nullspace->Mark(), map.child("null_space_repulsion"),
         "is the older name of nullspace: give one of them, not both");
  boolKey("nullspace", c.nullspace);
  boolKey("null_space_repulsion", c.nullspace);
  boolKey("all_active_pairs", c.all_active_pairs);
  boolKey("intra_arm_pairs", c.intra_arm_pairs);
  if (auto n = map.optional("body_pairs")) c.body_pairs = strict::boolean(source, *n, map.child("body_pairs"));

  boolKey("yielding", c.yielding);
  if (auto n = map.optional("yield_rule")) {
    const std::string rule = strict::string(source, *n, map.child("yield_rule"));
    if (!parseYieldRule(rule, c.yield_rule))
      fail(source, n->Mark(), map.child("yield_rule"),
           "unknown yield rule '" + rule + "' (expected priority, nearer_target or frees_sooner)");
  }
  if (auto n = map.optional("yield_arm")) {
    c.yield_arm = strict::string(source, *n, map.child("yield_arm"));
    if (c.yield_arm.empty()) fail(source, n->Mark(), map.child("yield_arm"), "must not be empty");
    const auto& arms = context.arm_names;
    if (std::find(arms.begin(), arms.end(), c.yield_arm) == arms.end())
      fail(source, n->Mark(), map.child("yield_arm"),
           "'" + c.yield_arm + "' is not an arm (the arms are: " + joined(arms) + ")");
  }
  positiveKey("yield_after", c.yield_after);
  positiveKey("yield_speed", c.yield_speed);
  return c;
}

}  // namespace sg::config
