// Arm names and tool frames for robots nobody configured (robot/arm_naming.h): names win
// over geometry, REP 103 (+y is left) decides when names say nothing, and the tool frame is
// the fixed link that names itself one. Also the URDF reader's refusal of broken elements.
#include <gtest/gtest.h>

#include <string>

#include "sphereguard/robot/arm_naming.h"
#include "sphereguard/robot/robot_model.h"
#include "support/test_support.h"
#include "test_urdfs.h"

namespace sg::robot {
namespace {

using test::TempDir;
using test::writeText;

// A torso with two six-joint arms: arm `a` mounted at y = +0.2 · side_a, arm `b` opposite.
// Link and joint names are prefix + "link"/"joint" + k; each tip carries fixed `flange`
// and `tool` links (named prefix + ...).
std::string twoArmUrdf(const std::string& prefix_a, const std::string& prefix_b, double side_a) {
  std::string out = "<?xml version=\"1.0\"?>\n<robot name=\"two\">\n  <link name=\"torso\"/>\n";
  auto arm = [&](const std::string& p, double y) {
    std::string parent = "torso";
    for (int k = 1; k <= 6; ++k) {
      const std::string link = p + "link" + std::to_string(k);
      out += "  <link name=\"" + link + "\"><collision><geometry><sphere radius=\"0.03\"/></geometry></collision></link>\n";
      out += "  <joint name=\"" + p + "joint" + std::to_string(k) + "\" type=\"revolute\"><parent link=\"" + parent +
             "\"/><child link=\"" + link + "\"/><origin xyz=\"" + (k == 1 ? "0 " + std::to_string(y) + " 1" : "0 0 0.1") +
             "\"/><axis xyz=\"" + (k % 2 ? "0 0 1" : "0 1 0") +
             "\"/><limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"1\"/></joint>\n";
      parent = link;
    }
    out += "  <link name=\"" + p + "flange\"/>\n  <joint name=\"" + p + "flange_fixed\" type=\"fixed\"><parent link=\"" +
           parent + "\"/><child link=\"" + p + "flange\"/></joint>\n";
    out += "  <link name=\"" + p + "tool0\"/>\n  <joint name=\"" + p + "tool_fixed\" type=\"fixed\"><parent link=\"" + p +
           "flange\"/><child link=\"" + p + "tool0\"/></joint>\n";
  };
  arm(prefix_a, 0.2 * side_a);
  arm(prefix_b, -0.2 * side_a);
  return out + "</robot>\n";
}

std::vector<NamedArm> armsOf(const std::string& urdf) {
  TempDir dir;
  return proposeNamedArms(RobotModel::load(writeText(dir.path() / "two.urdf", urdf)));
}

TEST(ArmNaming, SideWordsAndTokens) {
  EXPECT_EQ(sideNamedBy("left_s0"), "left");
  EXPECT_EQ(sideNamedBy("r_shoulder_pan_joint"), "right");
  EXPECT_EQ(sideNamedBy("arm_l_link2"), "left");
  EXPECT_EQ(sideNamedBy("link3_r"), "right");
  EXPECT_EQ(sideNamedBy("LeftArm4"), "left");
  EXPECT_EQ(sideNamedBy("panda_link4"), "");    // no side
  EXPECT_EQ(sideNamedBy("wrist_1_link"), "");   // a digit is no side
  EXPECT_EQ(sideNamedBy("roller"), "");          // 'r' only as a token
  EXPECT_EQ(sideNamedBy("left_to_right"), "");   // both: undecided
}

TEST(ArmNaming, NamesWinOverWhereTheArmStands) {
  // The `_r` arm stands at +y (the robot's own convention disagrees with REP 103): it is
  // still right, because every name on its chain says so.
  const auto arms = armsOf(twoArmUrdf("arm_r_", "arm_l_", +1));
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0].spec.name, "left");  // left first
  EXPECT_EQ(arms[0].spec.tip, "arm_l_link6");
  EXPECT_EQ(arms[1].spec.name, "right");
  EXPECT_EQ(arms[1].spec.tip, "arm_r_link6");
  EXPECT_NE(arms[1].evidence.find("say right"), std::string::npos) << arms[1].evidence;
}

TEST(ArmNaming, OneSidedNamesNameTheOtherArmToo) {
  const auto arms = armsOf(twoArmUrdf("l_", "b_", -1));  // l_ at -y; the other arm's names are silent
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0].spec.tip, "l_link6");
  EXPECT_EQ(arms[0].spec.name, "left");
  EXPECT_EQ(arms[1].spec.name, "right");
  EXPECT_NE(arms[1].evidence.find("other arm"), std::string::npos) << arms[1].evidence;
}

TEST(ArmNaming, SilentNamesFollowRep103) {
  for (const double side : {+1.0, -1.0}) {
    const auto arms = armsOf(twoArmUrdf("a_", "b_", side));
    ASSERT_EQ(arms.size(), 2u);
    EXPECT_EQ(arms[0].spec.name, "left");
    // Arm a stands at y = 0.2·side: left when side > 0.
    EXPECT_EQ(arms[0].spec.tip, side > 0 ? "a_link6" : "b_link6");
    EXPECT_NE(arms[0].evidence.find("REP 103"), std::string::npos) << arms[0].evidence;
    EXPECT_NE(arms[0].evidence.find("y = 0.200"), std::string::npos) << arms[0].evidence;
  }
}

TEST(ArmNaming, ToolFrameIsTheFixedLinkNamedTool) {
  const auto arms = armsOf(twoArmUrdf("a_", "b_", +1));
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0].spec.tool, "a_tool0");  // "tool" beats "flange", whatever the depth
  EXPECT_EQ(arms[1].spec.tool, "b_tool0");
}

TEST(ArmNaming, DemoRobotArmsAndTools) {
  const auto arms = proposeNamedArms(RobotModel::load(test::demoUrdf()));
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0].spec.name, "left");
  EXPECT_EQ(arms[0].spec.tip, "left_link7");
  EXPECT_EQ(arms[0].spec.tool, "left_tool");
  EXPECT_EQ(arms[1].spec.name, "right");
  EXPECT_EQ(arms[1].spec.tool, "right_tool");
}

// A collision element the reader cannot use is kept as an error naming the file, the link,
// the element and its line: a NaN origin, an inf rpy, an element without <geometry>.
TEST(UrdfBrokenElements, NanOriginInfRpyAndMissingGeometryAreNamedErrors) {
  TempDir dir;
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="broken">
  <link name="base">
    <collision><origin xyz="nan 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><origin xyz="0 0 0" rpy="0 inf 0"/><geometry><sphere radius="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0"/></visual>
  </link>
  <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>
)";
  const RobotModel model = RobotModel::load(writeText(dir.path() / "broken.urdf", urdf));
  const auto& base = model.link("base").collision.elements;
  ASSERT_EQ(base.size(), 2u);
  EXPECT_NE(base[0].error.find("broken.urdf: link 'base' collision[0] (line 4): origin xyz 'nan 0 0' is not finite"),
            std::string::npos)
      << base[0].error;
  // urdfdom gives up on the rest of the link's <collision>s after a bad one: said, not hidden.
  EXPECT_NE(base[1].error.find("collision[1] (line 5): urdfdom could not read it"), std::string::npos) << base[1].error;
  const auto& arm = model.link("arm");
  ASSERT_EQ(arm.collision.elements.size(), 1u);
  EXPECT_NE(arm.collision.elements[0].error.find("link 'arm' collision[0] (line 8): origin rpy '0 inf 0' is not finite"),
            std::string::npos)
      << arm.collision.elements[0].error;
  ASSERT_EQ(arm.visual.elements.size(), 1u);
  EXPECT_NE(arm.visual.elements[0].error.find("visual[0] (line 9): has no <geometry>"), std::string::npos)
      << arm.visual.elements[0].error;
}

}  // namespace
}  // namespace sg::robot
