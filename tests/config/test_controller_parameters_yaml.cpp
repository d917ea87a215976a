// The controller map of the control-point YAML: the keys added for runtime v2 (nullspace
// and its older name, body_pairs unset or set, the yielding settings), their errors, and
// write → read of every one. The robot config side is tests/robot/robot_config_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_yaml.h"
#include "support/test_support.h"
#include "synthetic_model.h"

namespace sg::config {
namespace {

// valid_minimal.yaml (one arm, "left") with its controller map replaced by `controller`
// (lines of "  key: value"). The map starts on line 51, so its first key is on line 52.
std::string withController(const std::string& controller) {
  std::string text = readFile(test::sourceDir() / "tests/config/valid_minimal.yaml");
  const std::string block = "controller:\n  rate_hz: 50.0\n  mode: guarded\n";
  const auto at = text.find(block);
  if (at == std::string::npos) throw std::logic_error("valid_minimal.yaml has no '" + block + "'");
  return text.replace(at, block.size(), "controller:\n" + controller);
}

ControllerParameters readController(const std::string& controller) {
  return parseControlDocument(withController(controller), "ctl.yaml").controller;
}

// The error must be ControlYaml and start "ctl.yaml: line LINE: controller.KEY: ".
void expectError(const std::string& controller, int line, const std::string& key, const std::string& needle) {
  try {
    (void)readController(controller);
    ADD_FAILURE() << "accepted:\n" << controller;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ControlYaml);
    const std::string message = e.what();
    const std::string prefix = "ctl.yaml: line " + std::to_string(line) + ": controller." + key + ": ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(ControllerParametersYaml, AbsentKeysTakeTheDefaults) {
  const ControllerParameters c = readController("  mode: guarded\n");
  const ControllerParameters defaults;
  EXPECT_FALSE(c.nullspace);
  EXPECT_FALSE(c.body_pairs.has_value());
  EXPECT_EQ(c.yielding, defaults.yielding);
  EXPECT_EQ(c.yield_rule, YieldRule::FreesSooner);
  EXPECT_EQ(c.yield_arm, "right");  // the default, although this model has no right arm
  EXPECT_EQ(c.yield_after, 1.0);
  EXPECT_EQ(c.yield_speed, 0.1);
}

TEST(ControllerParametersYaml, ReadsEveryNewKey) {
  const ControllerParameters c = readController(
      "  nullspace: true\n  body_pairs: false\n  yielding: false\n  yield_rule: priority\n  yield_arm: left\n"
      "  yield_after: 2.5\n  yield_speed: 0.05\n");
  EXPECT_TRUE(c.nullspace);
  EXPECT_EQ(c.body_pairs, std::optional<bool>(false));
  EXPECT_FALSE(c.yielding);
  EXPECT_EQ(c.yield_rule, YieldRule::Priority);
  EXPECT_EQ(c.yield_arm, "left");
  EXPECT_EQ(c.yield_after, 2.5);
  EXPECT_EQ(c.yield_speed, 0.05);
}

TEST(ControllerParametersYaml, ReadsEveryYieldRuleByItsName) {
  for (YieldRule rule : {YieldRule::Priority, YieldRule::NearerTarget, YieldRule::FreesSooner}) {
    EXPECT_EQ(readController("  yield_rule: " + std::string(yieldRuleName(rule)) + "\n").yield_rule, rule);
    YieldRule parsed = YieldRule::FreesSooner;
    EXPECT_TRUE(parseYieldRule(yieldRuleName(rule), parsed));
    EXPECT_EQ(parsed, rule);
  }
  YieldRule parsed = YieldRule::Priority;
  EXPECT_FALSE(parseYieldRule("Priority", parsed));
  EXPECT_EQ(parsed, YieldRule::Priority);
}

TEST(ControllerParametersYaml, OlderNullSpaceKeyIsASynonym) {
  EXPECT_TRUE(readController("  null_space_repulsion: true\n").nullspace);
  EXPECT_FALSE(readController("  null_space_repulsion: false\n").nullspace);
  EXPECT_TRUE(readController("  nullspace: true\n").nullspace);
  // Even with the same value, both names is an error, at the older one.
  expectError("  null_space_repulsion: true\n  nullspace: true\n", 52, "null_space_repulsion",
              "older name of nullspace: give one of them, not both");
}

TEST(ControllerParametersYaml, BadValuesNameFileLineAndKey) {
  expectError("  yield_rule: politest\n", 52, "yield_rule",
              "unknown yield rule 'politest' (expected priority, nearer_target or frees_sooner)");
  expectError("  yield_rule: [priority]\n", 52, "yield_rule", "must be a string");
  expectError("  mode: guarded\n  yield_arm: middle\n", 53, "yield_arm", "'middle' is not an arm (the arms are: left)");
  expectError("  yield_arm: \"\"\n", 52, "yield_arm", "must not be empty");
  expectError("  yield_after: 0\n", 52, "yield_after", "must be > 0");
  expectError("  yield_after: -1.5\n", 52, "yield_after", "must be > 0");
  expectError("  yield_after: .inf\n", 52, "yield_after", "must be finite");
  expectError("  yield_after: \"1.0\"\n", 52, "yield_after", "must be a number");
  expectError("  yield_speed: 0.0\n", 52, "yield_speed", "must be > 0");
  expectError("  yield_speed: .nan\n", 52, "yield_speed", "NaN");
  expectError("  yielding: sometimes\n", 52, "yielding", "true or false");
  expectError("  nullspace: 1\n", 52, "nullspace", "true or false");
  expectError("  body_pairs: on\n", 52, "body_pairs", "true or false");
  expectError("  beta_guard: 0\n", 52, "beta_guard", "(0, 1]");
  expectError("  beta_guard: 1.5\n", 52, "beta_guard", "(0, 1]");
  expectError("  yield_when: 3\n", 52, "yield_when", "unknown key");
  EXPECT_EQ(readController("  beta_guard: 1\n").beta_guard, 1.0);
}

TEST(ControllerParametersYaml, BodyPairsUnsetFollowTheModeSetHoldInBoth) {
  for (ControllerMode mode : {ControllerMode::Paper, ControllerMode::Guarded}) {
    ControllerParameters p;
    p.mode = mode;
    EXPECT_EQ(p.bodyPairsOn(), mode == ControllerMode::Guarded) << controllerModeName(mode);
    p.body_pairs = true;
    EXPECT_TRUE(p.bodyPairsOn()) << controllerModeName(mode);
    p.body_pairs = false;
    EXPECT_FALSE(p.bodyPairsOn()) << controllerModeName(mode);
  }
  // The same through the file.
  EXPECT_FALSE(readController("  mode: paper\n").bodyPairsOn());
  EXPECT_TRUE(readController("  mode: guarded\n").bodyPairsOn());
  EXPECT_TRUE(readController("  mode: paper\n  body_pairs: true\n").bodyPairsOn());
  EXPECT_FALSE(readController("  mode: guarded\n  body_pairs: false\n").bodyPairsOn());
}

// The controller map as written, from "controller:" to the next top-level key.
std::string writtenController(const ControlDocument& model) {
  const std::string text = toControlYamlText(model);
  const auto begin = text.find("\ncontroller:\n");
  const auto end = text.find("\nmetrics:", begin);
  return text.substr(begin + 1, end - begin);
}

TEST(ControllerParametersYaml, WriterUsesTheNewNamesAndWritesBodyPairsOnlyWhenSet) {
  ControlDocument model = test::syntheticModel(0);
  model.controller.body_pairs.reset();
  std::string written = writtenController(model);
  EXPECT_NE(written.find("  nullspace: true\n"), std::string::npos) << written;  // syntheticModel sets it
  EXPECT_EQ(written.find("null_space_repulsion"), std::string::npos) << written;
  EXPECT_EQ(written.find("body_pairs"), std::string::npos) << written;
  EXPECT_FALSE(parseControlDocument(toControlYamlText(model), "unset.yaml").controller.body_pairs.has_value());
  for (bool value : {true, false}) {
    model.controller.body_pairs = value;
    written = writtenController(model);
    EXPECT_NE(written.find(std::string("  body_pairs: ") + (value ? "true" : "false") + "\n"), std::string::npos) << written;
    EXPECT_EQ(parseControlDocument(toControlYamlText(model), "set.yaml").controller.body_pairs, std::optional<bool>(value));
  }
  for (const char* key : {"  yielding: ", "  yield_rule: ", "  yield_arm: ", "  yield_after: ", "  yield_speed: "})
    EXPECT_NE(written.find(key), std::string::npos) << key << " not in\n" << written;
}

TEST(ControllerParametersYaml, EveryNewFieldRoundTrips) {
  const ControlDocument base = test::syntheticModel(0);
  int combination = 0;
  for (bool nullspace : {false, true})
    for (std::optional<bool> body_pairs : {std::optional<bool>(), std::optional<bool>(true), std::optional<bool>(false)})
      for (YieldRule rule : {YieldRule::Priority, YieldRule::NearerTarget, YieldRule::FreesSooner}) {
        ControlDocument model = base;
        ControllerParameters& c = model.controller;
        c.nullspace = nullspace;
        c.body_pairs = body_pairs;
        c.yielding = combination % 2 == 0;
        c.yield_rule = rule;
        c.yield_arm = combination % 2 == 0 ? "left" : "right";
        c.yield_after = 0.1 + 0.2 * combination;  // awkward doubles
        c.yield_speed = 1.0 / (3.0 + combination);
        const std::string first = toControlYamlText(model);
        const ControllerParameters back = parseControlDocument(first, "rt.yaml").controller;
        EXPECT_EQ(back.nullspace, c.nullspace);
        EXPECT_EQ(back.body_pairs, c.body_pairs);
        EXPECT_EQ(back.yielding, c.yielding);
        EXPECT_EQ(back.yield_rule, c.yield_rule);
        EXPECT_EQ(back.yield_arm, c.yield_arm);
        EXPECT_EQ(back.yield_after, c.yield_after);
        EXPECT_EQ(back.yield_speed, c.yield_speed);
        EXPECT_EQ(toControlYamlText(parseControlDocument(first, "rt.yaml")), first) << "combination " << combination;
        ++combination;
      }
}

TEST(ControllerParametersYaml, DefaultYieldArmThatNamesNoArmIsLeftOut) {
  // valid_minimal.yaml has one arm, "left": the default "right" would not read back.
  const ControlDocument model = parseControlDocument(withController("  mode: guarded\n"), "one_arm.yaml");
  const std::string first = toControlYamlText(model);
  EXPECT_EQ(first.find("yield_arm"), std::string::npos) << first;
  const ControlDocument back = parseControlDocument(first, "one_arm_again.yaml");
  EXPECT_EQ(back.controller.yield_arm, "right");
  EXPECT_EQ(toControlYamlText(back), first);

  // Any other value is written, and one naming no arm is refused before anything is written.
  test::TempDir dir;
  ControlDocument bad = model;
  bad.controller.yield_arm = "middle";
  try {
    writeControlYaml(dir.path() / "bad.yaml", bad);
    ADD_FAILURE() << "written";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ControlYaml);
    EXPECT_NE(std::string(e.what()).find("controller.yield_arm: 'middle' is not an arm"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.yaml"));
  ControlDocument named = model;
  named.controller.yield_arm = "left";
  EXPECT_NE(toControlYamlText(named).find("  yield_arm: left\n"), std::string::npos);
}

TEST(ControllerParametersYaml, AFileWithTheOlderNameIsRewrittenWithTheNewOne) {
  const ControlDocument model = parseControlDocument(withController("  null_space_repulsion: true\n"), "old.yaml");
  const std::string written = toControlYamlText(model);
  EXPECT_NE(written.find("  nullspace: true\n"), std::string::npos) << written;
  EXPECT_EQ(written.find("null_space_repulsion"), std::string::npos) << written;
}

}  // namespace
}  // namespace sg::config
