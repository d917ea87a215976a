// Robot configs: the full format round-trips into the struct, every strictness rule fires
// with the key named, and the shipped configs/*.yaml fit the real robots.
#include <gtest/gtest.h>

#include <optional>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_model.h"
#include "sphereguard/robot/robot_config.h"
#include "support/test_support.h"
#include "test_urdfs.h"

namespace sg::robot {
namespace {

const char* kFull = R"(
robot: twin
urdf: ../robots/twin.urdf
geometry: visual
arms:
  left:  {base: torso, tip: left_hand, tool: left_gripper}
  right: {base: torso, tip: right_hand}
body_links: [head, pedestal]
repulsion_threshold: 0.06
link_margins: {left_hand: 0.03}
fit:
  method: cylinder
  objective: protrusion
  max_protrusion: 0.015
  spheres_per_link: 8
  link_spheres: {torso: 12}
  links: [left_hand, right_hand]
  mirror: true
  seed: 7
controller: {rate_hz: 100, v_max: 0.3, alpha: 5, damping: 0.1, mode: paper, beta_guard: 0.5, body_pairs: false}
simulation: {scenarios: [same_target, crossing], seconds: 10}
tuning: {trials: 20}
)";

TEST(RobotConfig, ParsesEveryKey) {
  const RobotConfig c = parseRobotConfig(kFull, "/cfg/dir/twin.yaml");
  EXPECT_EQ(c.robot, "twin");
  ASSERT_TRUE(c.urdf.has_value());
  EXPECT_EQ(*c.urdf, std::filesystem::path("/cfg/robots/twin.urdf"));
  EXPECT_EQ(c.geometry, GeometryKind::Visual);
  ASSERT_EQ(c.arms.size(), 2u);
  EXPECT_EQ(c.arms[0].name, "left");  // file order
  EXPECT_EQ(c.arms[0].tool, "left_gripper");
  EXPECT_EQ(c.arms[1].tip, "right_hand");
  EXPECT_EQ(c.arms[1].tool, "");
  EXPECT_EQ(c.findArm("right"), &c.arms[1]);
  EXPECT_EQ(c.findArm("middle"), nullptr);
  EXPECT_EQ(c.body_links, (std::vector<std::string>{"head", "pedestal"}));
  EXPECT_DOUBLE_EQ(c.repulsion_threshold, 0.06);
  EXPECT_DOUBLE_EQ(c.defaultMargin(), 0.03);  // rho/2 when no margin
  EXPECT_DOUBLE_EQ(c.marginOf("left_hand"), 0.03);
  EXPECT_DOUBLE_EQ(c.marginOf("right_hand"), 0.03);
  EXPECT_EQ(c.fit.method, FitMethod::Cylinder);
  EXPECT_EQ(c.fit.objective, FitObjective::Protrusion);
  EXPECT_EQ(c.fit.max_protrusion, std::optional<double>(0.015));
  EXPECT_EQ(c.fit.spheres_per_link, 8);
  EXPECT_FALSE(c.fit.spheres_per_arm.has_value());
  EXPECT_EQ(c.fit.link_spheres.at("torso"), 12);
  EXPECT_EQ(c.fit.links.size(), 2u);
  EXPECT_TRUE(c.fit.mirror);
  EXPECT_EQ(c.fit.seed, 7);
  EXPECT_DOUBLE_EQ(c.controller.rate_hz, 100);
  EXPECT_DOUBLE_EQ(c.controller.v_max, 0.3);
  EXPECT_DOUBLE_EQ(c.controller.alpha, 5);
  EXPECT_DOUBLE_EQ(c.controller.damping, 0.1);
  EXPECT_DOUBLE_EQ(c.controller.rho, 0.06);  // repulsion_threshold
  EXPECT_EQ(c.controller.mode, config::ControllerMode::Paper);
  EXPECT_DOUBLE_EQ(c.controller.beta_guard, 0.5);
  EXPECT_EQ(c.controller.body_pairs, std::optional<bool>(false));
  EXPECT_FALSE(c.controller.bodyPairsOn());
  EXPECT_NE(c.simulation_yaml.find("same_target"), std::string::npos);
  EXPECT_NE(c.tuning_yaml.find("trials: 20"), std::string::npos);
}

TEST(RobotConfig, MinimalConfigHasDefaults) {
  const RobotConfig c = parseRobotConfig("arms: {arm: {base: a, tip: b}}", "x.yaml");
  EXPECT_FALSE(c.urdf.has_value());
  EXPECT_EQ(c.geometry, GeometryKind::Collision);
  EXPECT_DOUBLE_EQ(c.repulsion_threshold, 0.05);
  EXPECT_DOUBLE_EQ(c.defaultMargin(), 0.025);
  EXPECT_EQ(c.fit.method, FitMethod::Optimized);
  EXPECT_EQ(c.fit.objective, FitObjective::Balanced);
  EXPECT_FALSE(c.fit.max_protrusion.has_value());
  const config::ControllerParameters defaults;
  EXPECT_EQ(c.controller.mode, config::ControllerMode::Guarded);
  EXPECT_DOUBLE_EQ(c.controller.rho, 0.05);
  EXPECT_EQ(c.controller.rate_hz, defaults.rate_hz);
  EXPECT_EQ(c.controller.beta_guard, defaults.beta_guard);
  EXPECT_FALSE(c.controller.nullspace);
  EXPECT_FALSE(c.controller.body_pairs.has_value());
  EXPECT_TRUE(c.controller.bodyPairsOn());
  EXPECT_EQ(c.controller.yielding, defaults.yielding);
  EXPECT_EQ(c.controller.yield_rule, defaults.yield_rule);
  EXPECT_EQ(c.controller.yield_arm, defaults.yield_arm);
  EXPECT_EQ(c.controller.yield_after, defaults.yield_after);
  EXPECT_EQ(c.controller.yield_speed, defaults.yield_speed);
  EXPECT_TRUE(c.simulation_yaml.empty());
  EXPECT_DOUBLE_EQ(parseRobotConfig("arms: {arm: {base: a, tip: b}}\nmargin: 0.01", "x.yaml").defaultMargin(), 0.01);
}

void expectConfigError(const std::string& yaml, const std::string& key, const std::string& needle = "") {
  try {
    (void)parseRobotConfig(yaml, "cfg.yaml");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::RobotConfig);
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("cfg.yaml: " + key + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(RobotConfig, StrictAboutKeysTypesAndValues) {
  const std::string arms = "arms: {arm: {base: a, tip: b}}\n";
  expectConfigError(arms + "colour: red", "colour", "unknown key");
  expectConfigError(arms + "fit: {spheres_per_arms: 3}", "fit.spheres_per_arms", "unknown key");
  expectConfigError(arms + "fit: {spheres_per_arm: ten}", "fit.spheres_per_arm", "integer");
  expectConfigError(arms + "fit: {spheres_per_arm: 2.5}", "fit.spheres_per_arm", "integer");
  expectConfigError(arms + "fit: {spheres_per_arm: 0}", "fit.spheres_per_arm", "positive");
  expectConfigError(arms + "fit: {spheres_per_arm: 10, tolerance: 0.3}", "fit", "at most one");
  expectConfigError(arms + "fit: {method: magic}", "fit.method");
  expectConfigError(arms + "fit: {objective: smallest}", "fit.objective", "'volume', 'protrusion' or 'balanced'");
  expectConfigError(arms + "fit: {max_protrusion: 0}", "fit.max_protrusion", "> 0");
  expectConfigError(arms + "fit: {max_protrusion: 2 cm}", "fit.max_protrusion");
  expectConfigError(arms + "fit: {mirror: true}", "fit.mirror", "two arms");
  expectConfigError(arms + "fit: {mirror: perhaps}", "fit.mirror", "true or false");
  expectConfigError(arms + "fit: {links: head}", "fit.links", "list");
  expectConfigError(arms + "fit: {link_spheres: {a: -1}}", "fit.link_spheres.a", "positive");
  expectConfigError(arms + "geometry: both", "geometry");
  expectConfigError(arms + "repulsion_threshold: -0.1", "repulsion_threshold", "> 0");
  expectConfigError(arms + "repulsion_threshold: [1]", "repulsion_threshold", "number");
  expectConfigError(arms + "margin: -1", "margin", ">= 0");
  expectConfigError(arms + "link_margins: {a: x}", "link_margins.a", "number");
  expectConfigError(arms + "controller: {mode: fast}", "controller.mode");
  expectConfigError(arms + "controller: {beta_guard: 2}", "controller.beta_guard");
  expectConfigError(arms + "controller: {rate: 50}", "controller.rate", "unknown key");
  expectConfigError(arms + "simulation: 3", "simulation", "mapping");
  expectConfigError("robot: x", "arms", "missing");
  expectConfigError("arms: {left: {base: a}}", "arms.left.tip", "missing");
  expectConfigError("arms: {left: {base: a, tip: b, tol: c}}", "arms.left.tol", "unknown key");
  expectConfigError("arms: [a, b]", "arms", "mapping");
  expectConfigError("arms: {left: {base: a, tip: b}\n", "line 2", "invalid YAML");
  expectConfigError("- just\n- a list\n", "(top level)", "mapping");
  expectConfigError(arms + "acceleration_limits: 0", "acceleration_limits", "> 0");
  expectConfigError(arms + "acceleration_limits: {j1: -2}", "acceleration_limits.j1", "> 0");
}

TEST(RobotConfig, AccelerationLimitsOneForAllOrPerJointElseTheDefault) {
  const RobotConfig none = parseRobotConfig("arms: {arm: {base: a, tip: b}}\n", "cfg.yaml");
  // Default: the velocity limit reached from rest in 0.25 s.
  EXPECT_DOUBLE_EQ(none.accelerationOf("j1", 2.0), 8.0);
  const RobotConfig all = parseRobotConfig("arms: {arm: {base: a, tip: b}}\nacceleration_limits: 5\n", "cfg.yaml");
  EXPECT_DOUBLE_EQ(all.accelerationOf("j1", 2.0), 5.0);
  const RobotConfig some =
      parseRobotConfig("arms: {arm: {base: a, tip: b}}\nacceleration_limits: {j2: 12.5}\n", "cfg.yaml");
  EXPECT_DOUBLE_EQ(some.accelerationOf("j2", 2.0), 12.5);
  EXPECT_DOUBLE_EQ(some.accelerationOf("j1", 1.0), 4.0);
}

const std::string kTwoArms = "arms: {left: {base: t, tip: l}, right: {base: t, tip: r}}\n";

TEST(RobotConfig, ReadsTheControllerKeysOfTheControlPointYaml) {
  const RobotConfig c = parseRobotConfig(kTwoArms +
                                             "repulsion_threshold: 0.07\n"
                                             "controller:\n"
                                             "  guard_clearance: 0.01\n"
                                             "  nullspace: true\n"
                                             "  all_active_pairs: true\n"
                                             "  intra_arm_pairs: true\n"
                                             "  body_pairs: true\n"
                                             "  yielding: false\n"
                                             "  yield_rule: priority\n"
                                             "  yield_arm: left\n"
                                             "  yield_after: 2.5\n"
                                             "  yield_speed: 0.05\n",
                                         "x.yaml");
  const config::ControllerParameters& p = c.controller;
  EXPECT_DOUBLE_EQ(p.rho, 0.07);
  EXPECT_DOUBLE_EQ(p.guard_clearance, 0.01);
  EXPECT_TRUE(p.nullspace);
  EXPECT_TRUE(p.all_active_pairs);
  EXPECT_TRUE(p.intra_arm_pairs);
  EXPECT_EQ(p.body_pairs, std::optional<bool>(true));
  EXPECT_FALSE(p.yielding);
  EXPECT_EQ(p.yield_rule, config::YieldRule::Priority);
  EXPECT_EQ(p.yield_arm, "left");
  EXPECT_DOUBLE_EQ(p.yield_after, 2.5);
  EXPECT_DOUBLE_EQ(p.yield_speed, 0.05);
  EXPECT_EQ(parseRobotConfig(kTwoArms + "controller: {yield_rule: nearer_target}", "x.yaml").controller.yield_rule,
            config::YieldRule::NearerTarget);
  EXPECT_EQ(parseRobotConfig(kTwoArms + "controller: {yield_rule: frees_sooner}", "x.yaml").controller.yield_rule,
            config::YieldRule::FreesSooner);
}

TEST(RobotConfig, OlderNullSpaceKeyIsASynonym) {
  EXPECT_TRUE(parseRobotConfig(kTwoArms + "controller: {null_space_repulsion: true}", "x.yaml").controller.nullspace);
  EXPECT_FALSE(parseRobotConfig(kTwoArms + "controller: {null_space_repulsion: false}", "x.yaml").controller.nullspace);
  expectConfigError(kTwoArms + "controller: {nullspace: true, null_space_repulsion: true}",
                    "controller.null_space_repulsion", "older name of nullspace");
}

TEST(RobotConfig, BodyPairsUnsetFollowTheModeSetHoldInBoth) {
  auto controller = [](const std::string& map) {
    return parseRobotConfig(kTwoArms + "controller: " + map, "x.yaml").controller;
  };
  EXPECT_FALSE(controller("{mode: paper}").body_pairs.has_value());
  EXPECT_FALSE(controller("{mode: paper}").bodyPairsOn());
  EXPECT_TRUE(controller("{mode: guarded}").bodyPairsOn());
  EXPECT_TRUE(controller("{mode: paper, body_pairs: true}").bodyPairsOn());
  EXPECT_FALSE(controller("{mode: guarded, body_pairs: false}").bodyPairsOn());
}

TEST(RobotConfig, BadControllerValuesNameTheFileAndKey) {
  expectConfigError(kTwoArms + "controller: {yield_rule: politest}", "controller.yield_rule",
                    "unknown yield rule 'politest' (expected priority, nearer_target or frees_sooner)");
  expectConfigError(kTwoArms + "controller: {yield_arm: middle}", "controller.yield_arm",
                    "'middle' is not an arm (the arms are: left, right)");
  // Checked against this config's arms: a one-arm config has no "right".
  expectConfigError("arms: {arm: {base: a, tip: b}}\ncontroller: {yield_arm: right}", "controller.yield_arm",
                    "(the arms are: arm)");
  expectConfigError(kTwoArms + "controller: {yield_arm: ''}", "controller.yield_arm", "must not be empty");
  expectConfigError(kTwoArms + "controller: {yield_after: 0}", "controller.yield_after", "must be > 0");
  expectConfigError(kTwoArms + "controller: {yield_after: .inf}", "controller.yield_after", "must be finite");
  expectConfigError(kTwoArms + "controller: {yield_speed: -0.1}", "controller.yield_speed", "must be > 0");
  expectConfigError(kTwoArms + "controller: {yielding: maybe}", "controller.yielding", "true or false");
  expectConfigError(kTwoArms + "controller: {body_pairs: yes}", "controller.body_pairs", "true or false");
  expectConfigError(kTwoArms + "controller: {beta_guard: 0}", "controller.beta_guard", "(0, 1]");
  // rho is the top-level repulsion_threshold here.
  expectConfigError(kTwoArms + "controller: {rho: 0.05}", "controller.rho", "repulsion_threshold");
  expectConfigError(kTwoArms + "controller: 3", "controller", "must be a map");
  // The message names the key alone, without the line of the control-point YAML's form.
  try {
    (void)parseRobotConfig(kTwoArms + "controller: {yield_after: 0}", "cfg.yaml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml: controller.yield_after: must be > 0, got 0");
  }
}

TEST(RobotConfig, MissingFileIsAnIoError) {
  try {
    (void)loadRobotConfig("/nonexistent/cfg.yaml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
  }
}

// The shipped configs load and name links that exist in the real robots, with the arms'
// degrees of freedom the robots have.
struct ShippedConfig {
  const char* config;
  const char* urdf;
  std::vector<int> dofs;
};

class ShippedConfigs : public ::testing::TestWithParam<ShippedConfig> {};

TEST_P(ShippedConfigs, FitTheRealRobot) {
  SG_REQUIRE_ROBOT_FILE(urdf, GetParam().urdf);
  const RobotConfig config = loadRobotConfig(test::sourceDir() / "configs" / GetParam().config);
  LoadOptions options;
  options.load_meshes = false;
  const RobotModel model = RobotModel::load(urdf, options);
  EXPECT_NO_THROW(checkRobotConfigAgainst(config, model));
  ASSERT_EQ(config.arms.size(), GetParam().dofs.size());
  for (size_t i = 0; i < config.arms.size(); ++i) {
    const auto& arm = config.arms[i];
    EXPECT_EQ(model.chain(arm.base, arm.tip, arm.tool).dof(), GetParam().dofs[i]) << arm.name;
  }
  if (config.arms.size() == 2) {
    // "left" is on +y of the root frame.
    ASSERT_NE(config.findArm("left"), nullptr);
    EXPECT_GT(model.zeroPose(config.findArm("left")->tip).translation().y(),
              model.zeroPose(config.findArm("right")->tip).translation().y());
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedConfigs,
                         ::testing::Values(ShippedConfig{"baxter.yaml", "baxter/baxter_description/urdf/baxter.urdf", {7, 7}},
                                           ShippedConfig{"panda.yaml", "panda/franka_panda.urdf", {7}},
                                           ShippedConfig{"dual_ur10e.yaml", "dual_ur10e/dual_ur10e.urdf", {6, 6}}));

TEST(RobotConfig, CheckAgainstModelNamesTheKey) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  LoadOptions options;
  options.load_meshes = false;
  const RobotModel model = RobotModel::load(urdf, options);
  auto expectKey = [&](const std::string& yaml, const std::string& key, ErrorKind kind) {
    try {
      checkRobotConfigAgainst(parseRobotConfig(yaml, "p.yaml"), model);
      ADD_FAILURE() << yaml;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), kind) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("p.yaml: " + key + ": ", 0), 0u) << e.what();
    }
  };
  expectKey("arms: {arm: {base: panda_link0, tip: panda_hnd}}", "arms.arm.tip", ErrorKind::Arm);
  expectKey("arms: {arm: {base: panda_link7, tip: panda_link0}}", "arms.arm", ErrorKind::Arm);
  expectKey("arms: {arm: {base: panda_link0, tip: panda_hand}}\nbody_links: [table]", "body_links[0]", ErrorKind::RobotConfig);
  expectKey("arms: {arm: {base: panda_link0, tip: panda_hand}}\nfit: {link_spheres: {l9: 3}}", "fit.link_spheres.l9",
            ErrorKind::RobotConfig);
  expectKey("arms: {arm: {base: panda_link0, tip: panda_hand}}\nacceleration_limits: {panda_finger_joint1: 3}",
            "acceleration_limits.panda_finger_joint1", ErrorKind::RobotConfig);
}

}  // namespace
}  // namespace sg::robot
