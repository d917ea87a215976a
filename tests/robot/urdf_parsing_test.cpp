// URDF parsing on small hand-written URDFs: joint types, limits, origins, primitives,
// mesh URI resolution, error messages, fixed-link merging, chains and arm proposals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "sphereguard/common/error.h"
#include "sphereguard/robot/mesh_topology.h"
#include "sphereguard/robot/robot_model.h"
#include "support/test_support.h"
#include "test_urdfs.h"

namespace sg::robot {
namespace {

using test::TempDir;
using test::writeText;

// Every joint type, primitives with origins, a mesh by relative path, a fixed child.
const char* kAllJoints = R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base">
    <collision><origin xyz="0 0 0.5" rpy="0 0 0"/><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
  </link>
  <link name="a">
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
    <collision><origin xyz="0 0 0.2"/><geometry><sphere radius="0.04"/></geometry></collision>
    <visual><geometry><mesh filename="meshes/tet.stl" scale="2 3 4"/></geometry></visual>
  </link>
  <link name="b"/>
  <link name="c"/>
  <link name="c_helper">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="tool"/>
  <joint name="j_rev" type="revolute">
    <parent link="base"/><child link="a"/>
    <origin xyz="0 0 1" rpy="0 0 0.5"/><axis xyz="0 0 2"/>
    <limit lower="-1.5" upper="2" effort="10" velocity="3"/>
  </joint>
  <joint name="j_cont" type="continuous">
    <parent link="a"/><child link="b"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j_pri" type="prismatic">
    <parent link="b"/><child link="c"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" effort="5" velocity="0.2"/>
  </joint>
  <joint name="j_fix" type="fixed">
    <parent link="c"/><child link="c_helper"/><origin xyz="0 0.1 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <joint name="j_tool" type="fixed">
    <parent link="c_helper"/><child link="tool"/><origin xyz="0 0 0.25"/>
  </joint>
</robot>
)";

struct MiniRobot {
  TempDir dir;
  std::filesystem::path urdf;
  MiniRobot() {
    writeText(dir.path() / "meshes/tet.stl", test::tetrahedronStl());
    urdf = writeText(dir.path() / "mini.urdf", kAllJoints);
  }
};

TEST(UrdfParsing, ReadsJointTypesLimitsOriginsAndAxes) {
  MiniRobot mini;
  const RobotModel model = RobotModel::load(mini.urdf);
  EXPECT_EQ(model.name(), "mini");
  EXPECT_EQ(model.rootLink(), "base");
  ASSERT_EQ(model.links().size(), 6u);
  ASSERT_EQ(model.joints().size(), 5u);
  EXPECT_EQ(model.links().front().name, "base");  // parents first

  const Joint& rev = *model.findJoint("j_rev");
  EXPECT_EQ(rev.kind, JointKind::Revolute);
  EXPECT_DOUBLE_EQ(rev.lower, -1.5);
  EXPECT_DOUBLE_EQ(rev.upper, 2.0);
  EXPECT_DOUBLE_EQ(rev.max_velocity, 3.0);
  EXPECT_DOUBLE_EQ(rev.max_effort, 10.0);
  EXPECT_TRUE(rev.axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalized from (0 0 2)
  EXPECT_TRUE(rev.origin.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(rev.origin.linear().isApprox(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()));

  const Joint& cont = *model.findJoint("j_cont");
  EXPECT_EQ(cont.kind, JointKind::Continuous);
  EXPECT_TRUE(std::isinf(cont.lower) && cont.lower < 0);
  EXPECT_TRUE(std::isinf(cont.upper) && cont.upper > 0);
  EXPECT_EQ(model.findJoint("j_pri")->kind, JointKind::Prismatic);
  EXPECT_EQ(model.findJoint("j_fix")->kind, JointKind::Fixed);
  EXPECT_EQ(model.findLink("c")->parent_joint, "j_pri");
  EXPECT_EQ(model.findLink("nope"), nullptr);
  EXPECT_THROW(model.link("nope"), Error);
}

TEST(UrdfParsing, PrimitivesAreTessellatedInTheLinkFrame) {
  MiniRobot mini;
  const RobotModel model = RobotModel::load(mini.urdf);
  // Box 0.2 x 0.4 x 0.6 at z = 0.5: exact bounds and volume.
  const Link& base = model.link("base");
  ASSERT_EQ(base.collision.elements.size(), 1u);
  const auto box = base.collision.merged.bounds();
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(-0.1, -0.2, 0.2), 1e-12));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(0.1, 0.2, 0.8), 1e-12));
  const MeshTopology box_topology = analyzeTopology(base.collision.merged);
  EXPECT_TRUE(box_topology.closed());
  EXPECT_NEAR(box_topology.signed_volume, 0.2 * 0.4 * 0.6, 1e-12);

  // Cylinder turned by pitch 90 degrees: its axis is x, centred at x = 0.1; length 0.3.
  const Link& a = model.link("a");
  ASSERT_EQ(a.collision.elements.size(), 2u);
  const GeometryElement& cyl = a.collision.elements[0];
  EXPECT_EQ(cyl.shape, GeometryElement::Shape::Cylinder);
  EXPECT_TRUE(cyl.error.empty()) << cyl.error;
  const auto cb = cyl.mesh.bounds();
  EXPECT_NEAR(cb.min().x(), 0.1 - 0.15, 1e-12);
  EXPECT_NEAR(cb.max().x(), 0.1 + 0.15, 1e-12);
  const double vertex_radius = 0.05 / std::cos(std::numbers::pi / 48);
  EXPECT_NEAR(cb.max().y(), vertex_radius, 1e-9);  // polygon vertex on +y at angle 90°
  EXPECT_NEAR(cb.max().z(), vertex_radius, 1e-9);
  // The sphere's centre is at z = 0.2; the merged mesh holds both elements.
  const GeometryElement& sph = a.collision.elements[1];
  EXPECT_TRUE(sph.mesh.bounds().center().isApprox(Eigen::Vector3d(0, 0, 0.2), 1e-9));
  EXPECT_EQ(a.collision.merged.triangles.size(), cyl.mesh.triangles.size() + sph.mesh.triangles.size());
}

TEST(UrdfParsing, RelativeMeshPathWithScale) {
  MiniRobot mini;
  const RobotModel model = RobotModel::load(mini.urdf);
  const GeometryElement& mesh = model.link("a").visual.elements.at(0);
  EXPECT_TRUE(mesh.error.empty()) << mesh.error;
  EXPECT_EQ(mesh.uri, "meshes/tet.stl");
  EXPECT_EQ(std::filesystem::path(mesh.source), (mini.dir.path() / "meshes/tet.stl").lexically_normal());
  const auto b = mesh.mesh.bounds();
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(b.max().isApprox(Eigen::Vector3d(2, 3, 4)));
  const MeshTopology topo = analyzeTopology(mesh.mesh);
  EXPECT_TRUE(topo.closed());
  EXPECT_NEAR(topo.signed_volume, 2.0 * 3.0 * 4.0 / 6.0, 1e-9);  // scaled unit tetrahedron
}

std::string oneMeshUrdf(const std::string& filename) {
  return "<robot name='m'><link name='l'><visual><geometry><mesh filename='" + filename +
         "'/></geometry></visual></link></robot>";
}

TEST(UrdfParsing, PackageUriFoundByWalkingUpFromTheUrdf) {
  TempDir dir;
  writeText(dir.path() / "my_description/meshes/tet.stl", test::tetrahedronStl());
  const auto urdf = writeText(dir.path() / "my_description/urdf/robot.urdf", oneMeshUrdf("package://my_description/meshes/tet.stl"));
  const RobotModel model = RobotModel::load(urdf);
  const GeometryElement& e = model.link("l").visual.elements.at(0);
  EXPECT_TRUE(e.error.empty()) << e.error;
  EXPECT_EQ(std::filesystem::path(e.source), (dir.path() / "my_description/meshes/tet.stl").lexically_normal());
  EXPECT_EQ(e.mesh.triangles.size(), 4u);
}

TEST(UrdfParsing, PackageUriFromPackageDirsAndRosPackagePath) {
  TempDir dir;
  writeText(dir.path() / "elsewhere/pkg_x/meshes/tet.stl", test::tetrahedronStl());
  const auto urdf = writeText(dir.path() / "urdf/robot.urdf", oneMeshUrdf("package://pkg_x/meshes/tet.stl"));

  // Not findable: a clear error naming the package and the option to use.
  {
    const RobotModel model = RobotModel::load(urdf);
    const std::string& error = model.link("l").visual.elements.at(0).error;
    EXPECT_NE(error.find("package 'pkg_x'"), std::string::npos) << error;
    EXPECT_NE(error.find("--package-dir"), std::string::npos) << error;
    EXPECT_NE(error.find("link 'l' visual[0]"), std::string::npos) << error;
  }
  // --package-dir PKG=DIR
  {
    LoadOptions options;
    options.package_dirs["pkg_x"] = dir.path() / "elsewhere/pkg_x";
    const RobotModel model = RobotModel::load(urdf, options);
    EXPECT_TRUE(model.link("l").visual.elements.at(0).error.empty());
    EXPECT_EQ(model.link("l").visual.merged.triangles.size(), 4u);
  }
  // ROS_PACKAGE_PATH holding the package's parent folder
  {
    const char* old = std::getenv("ROS_PACKAGE_PATH");
    const std::string saved = old ? old : "";
    setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (dir.path() / "elsewhere").string()).c_str(), 1);
    const RobotModel model = RobotModel::load(urdf);
    if (old) setenv("ROS_PACKAGE_PATH", saved.c_str(), 1); else unsetenv("ROS_PACKAGE_PATH");
    EXPECT_TRUE(model.link("l").visual.elements.at(0).error.empty()) << model.link("l").visual.elements.at(0).error;
  }
}

TEST(UrdfParsing, FileUri) {
  TempDir dir;
  const auto stl = writeText(dir.path() / "abs/tet.stl", test::tetrahedronStl());
  const auto urdf = writeText(dir.path() / "robot.urdf", oneMeshUrdf("file://" + stl.string()));
  const RobotModel model = RobotModel::load(urdf);
  const GeometryElement& e = model.link("l").visual.elements.at(0);
  EXPECT_TRUE(e.error.empty()) << e.error;
  EXPECT_EQ(e.mesh.triangles.size(), 4u);
}

TEST(UrdfParsing, MissingMeshIsRecordedAndTheRestLoads) {
  TempDir dir;
  writeText(dir.path() / "tet.stl", test::tetrahedronStl());
  const auto urdf = writeText(dir.path() / "robot.urdf", R"(<robot name='m'>
    <link name='torso'>
      <visual><geometry><mesh filename='missing/base_link.DAE'/></geometry></visual>
      <visual><geometry><mesh filename='tet.stl'/></geometry></visual>
      <visual><geometry><mesh filename='tet.xyz123'/></geometry></visual>
    </link></robot>)");
  writeText(dir.path() / "tet.xyz123", "not a mesh");
  const RobotModel model = RobotModel::load(urdf);
  const auto& elements = model.link("torso").visual.elements;
  ASSERT_EQ(elements.size(), 3u);
  const std::string expected = urdf.string() + ": link 'torso' visual[0]: mesh file " +
                               (dir.path() / "missing/base_link.DAE").string() + " does not exist";
  EXPECT_EQ(elements[0].error, expected);
  EXPECT_TRUE(elements[0].mesh.empty());
  EXPECT_TRUE(elements[1].error.empty());
  EXPECT_NE(elements[2].error.find("visual[2]"), std::string::npos);
  EXPECT_NE(elements[2].error.find("unsupported"), std::string::npos) << elements[2].error;
  EXPECT_EQ(model.link("torso").visual.merged.triangles.size(), 4u);  // only the good one
}

TEST(UrdfParsing, CorruptAndNanMeshesAreRecorded) {
  TempDir dir;
  writeText(dir.path() / "broken.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
  writeText(dir.path() / "nan.stl", test::nanTriangleBinaryStl());
  writeText(dir.path() / "empty.obj", "# nothing\n");
  const auto urdf = writeText(dir.path() / "robot.urdf", R"(<robot name='m'><link name='l'>
      <collision><geometry><mesh filename='broken.stl'/></geometry></collision>
      <collision><geometry><mesh filename='nan.stl'/></geometry></collision>
      <collision><geometry><mesh filename='empty.obj'/></geometry></collision>
      <collision><geometry><box size='1 1 1'/></geometry></collision>
    </link></robot>)");
  const RobotModel model = RobotModel::load(urdf);
  const auto& elements = model.link("l").collision.elements;
  ASSERT_EQ(elements.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(elements[i].error.empty()) << "element " << i;
    EXPECT_NE(elements[i].error.find("collision[" + std::to_string(i) + "]"), std::string::npos) << elements[i].error;
    EXPECT_TRUE(elements[i].mesh.empty());
  }
  EXPECT_TRUE(elements[3].error.empty());
  EXPECT_EQ(model.link("l").collision.merged.triangles.size(), 12u);
}

void expectUrdfError(const std::string& xml, const std::string& needle) {
  TempDir dir;
  const auto urdf = writeText(dir.path() / "bad.urdf", xml);
  try {
    (void)RobotModel::load(urdf);
    ADD_FAILURE() << "no error for: " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Urdf);
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(urdf.string() + ": ", 0), 0u) << message;  // names the file first
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(UrdfParsing, MalformedXml) {
  expectUrdfError("<robot name='x'>\n<link name='a'>\n</robot>", "malformed XML");
  expectUrdfError("<robot name='x'>\n<link name='a'>\n</robot>", "line ");
  expectUrdfError("<notarobot/>", "<robot>");
}

TEST(UrdfParsing, TwoRootsAndLoopsNameTheElements) {
  expectUrdfError("<robot name='x'><link name='a'/><link name='b'/></robot>", "link 'b'");
  expectUrdfError("<robot name='x'><link name='a'/><link name='b'/></robot>", "two roots");
  // b and c form a cycle hanging off nothing: every link of the cycle has a parent.
  expectUrdfError(R"(<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
    <joint name='j1' type='fixed'><parent link='b'/><child link='c'/></joint>
    <joint name='j2' type='fixed'><parent link='c'/><child link='b'/></joint></robot>)",
                  "joint loop");
  // a → b → c plus c → b: b gets two parents.
  expectUrdfError(R"(<robot name='x'><link name='a'/><link name='b'/><link name='c'/>
    <joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>
    <joint name='j2' type='fixed'><parent link='b'/><child link='c'/></joint>
    <joint name='j3' type='fixed'><parent link='c'/><child link='b'/></joint></robot>)",
                  "joint 'j3'");
  expectUrdfError(R"(<robot name='x'><link name='a'/>
    <joint name='j1' type='fixed'><parent link='a'/><child link='zz'/></joint></robot>)",
                  "'zz' is not defined");
  expectUrdfError(R"(<robot name='x'><link name='a'/><link name='b'/>
    <joint name='j1' type='revolute'><parent link='a'/><child link='b'/></joint></robot>)",
                  "j1");  // revolute without <limit>, named with its line before urdfdom sees it
}

TEST(UrdfParsing, MissingUrdfFileIsAnIoError) {
  try {
    (void)RobotModel::load("/nonexistent/robot.urdf");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
  }
}

TEST(RobotModelTree, FixedLinksMergeIntoTheMovingAncestor) {
  MiniRobot mini;
  const RobotModel model = RobotModel::load(mini.urdf);
  auto [ancestor, offset] = model.movingAncestor("tool");
  EXPECT_EQ(ancestor, "c");
  // c → c_helper: (0, 0.1, 0) rotated 90° about x; then 0.25 along c_helper's z = -y of c.
  EXPECT_TRUE(offset.translation().isApprox(Eigen::Vector3d(0, 0.1 - 0.25, 0), 1e-12)) << offset.translation().transpose();
  EXPECT_EQ(model.movingAncestor("c").first, "c");
  EXPECT_EQ(model.movingAncestor("base").first, "base");

  const auto body = model.rigidBodyLinks("c");
  ASSERT_EQ(body.size(), 3u);
  EXPECT_EQ(body[0], "c");
  EXPECT_EQ(body[1], "c_helper");
  EXPECT_EQ(body[2], "tool");
  // c_helper's box (0.1 cube at z = 0.1 in c_helper) lands at y = 0.1 - 0.1 = 0 ± 0.05... in c:
  // c_helper z axis = -y of c, so the box centre is at (0, 0.1 - 0.1, 0) = (0, 0, 0).
  const Mesh merged = model.rigidBodyMesh("c", GeometryKind::Collision);
  ASSERT_EQ(merged.triangles.size(), 12u);
  EXPECT_TRUE(merged.bounds().center().isZero(1e-12)) << merged.bounds().center().transpose();
  EXPECT_TRUE(model.rigidBodyMesh("b", GeometryKind::Collision).empty());
}

TEST(RobotModelTree, ZeroPoseAndChain) {
  MiniRobot mini;
  const RobotModel model = RobotModel::load(mini.urdf);
  const Eigen::Isometry3d a = model.zeroPose("a");
  EXPECT_TRUE(a.translation().isApprox(Eigen::Vector3d(0, 0, 1)));
  // b at zero config: a's frame (yaw 0.5 at z = 1) then 0.3 along a's x.
  EXPECT_TRUE(model.zeroPose("b").translation().isApprox(Eigen::Vector3d(0.3 * std::cos(0.5), 0.3 * std::sin(0.5), 1)));

  const kin::Chain chain = model.chain("base", "c", "tool");
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_EQ(chain.joints()[0].link, "a");
  EXPECT_EQ(chain.joints()[1].type, kin::JointType::Continuous);
  EXPECT_TRUE(std::isinf(chain.joints()[1].upper));
  EXPECT_EQ(chain.joints()[2].type, kin::JointType::Prismatic);
  EXPECT_EQ(chain.frameOfLink("c"), 3);
  EXPECT_EQ(chain.frameOfLink("c_helper"), -1);
  EXPECT_TRUE(chain.tipOffset().isApprox(model.movingAncestor("tool").second));

  // At zero, forward kinematics reproduce the zero poses; the prismatic joint moves along x of c.
  kin::ChainPose pose(chain.dof());
  chain.forward(Eigen::Vector3d::Zero(), pose);
  EXPECT_TRUE(pose.tip.isApprox(model.zeroPose("tool"), 1e-12));
  chain.forward(Eigen::Vector3d(0, 0, 0.3), pose);
  EXPECT_TRUE(pose.frames[3].translation().isApprox(model.zeroPose("c").translation() + model.zeroPose("c").linear() * Eigen::Vector3d(0.3, 0, 0)));

  // Tip given as a fixed-attached link: its offset from the last moving link.
  const kin::Chain to_helper = model.chain("base", "c_helper");
  EXPECT_EQ(to_helper.dof(), 3);
  EXPECT_TRUE(to_helper.tipOffset().isApprox(model.findJoint("j_fix")->origin));
  // Sub-chain starting mid-tree carries the mount.
  const kin::Chain sub = model.chain("a", "c");
  EXPECT_EQ(sub.dof(), 2);
  EXPECT_TRUE(sub.mount().isApprox(model.zeroPose("a")));

  auto expectArmError = [&](auto call) {
    try {
      call();
      ADD_FAILURE();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Arm) << e.what();
    }
  };
  expectArmError([&] { model.chain("c", "a"); });          // tip above base
  expectArmError([&] { model.chain("base", "nope"); });    // no such link
  expectArmError([&] { model.chain("c", "tool"); });       // no movable joint
  expectArmError([&] { model.chain("base", "b", "tool"); });  // tool not on the last moving link
}

// A two-armed toy: a torso with two 6-joint arms, each ending in a two-finger gripper.
std::string twoArmUrdf() {
  std::string xml = "<robot name='twin'><link name='torso'/>";
  for (const std::string side : {"l", "r"}) {
    std::string parent = "torso";
    xml += "<link name='" + side + "_mount'/><joint name='" + side + "_mount_j' type='fixed'><parent link='torso'/><child link='" +
           side + "_mount'/><origin xyz='0 " + (side == "l" ? "0.3" : "-0.3") + " 0.5'/></joint>";
    parent = side + "_mount";
    for (int i = 1; i <= 6; ++i) {
      const std::string link = side + "_link" + std::to_string(i);
      xml += "<link name='" + link + "'/><joint name='" + side + "_j" + std::to_string(i) +
             "' type='revolute'><parent link='" + parent + "'/><child link='" + link +
             "'/><origin xyz='0 0 0.1'/><axis xyz='" + (i % 2 ? "0 0 1" : "0 1 0") +
             "'/><limit lower='-2' upper='2' effort='1' velocity='1'/></joint>";
      parent = link;
    }
    for (const std::string finger : {"a", "b"})
      xml += "<link name='" + side + "_finger_" + finger + "'/><joint name='" + side + "_finger_" + finger +
             "_j' type='prismatic'><parent link='" + parent + "'/><child link='" + side + "_finger_" + finger +
             "'/><axis xyz='0 1 0'/><limit lower='0' upper='0.04' effort='1' velocity='1'/></joint>";
  }
  // A head with one joint: movable, but far from an arm.
  xml += "<link name='head'/><joint name='pan' type='continuous'><parent link='torso'/><child link='head'/></joint>";
  return xml + "</robot>";
}

TEST(RobotModelTree, ProposesTwoDisjointArmsIgnoringFingers) {
  TempDir dir;
  const auto urdf = writeText(dir.path() / "twin.urdf", twoArmUrdf());
  const RobotModel model = RobotModel::load(urdf);
  const auto arms = model.proposeArms();
  ASSERT_EQ(arms.size(), 2u);
  for (const auto& arm : arms) {
    EXPECT_EQ(arm.movable_joints, 6);
    const std::string side = arm.tip_link.substr(0, 1);
    EXPECT_EQ(arm.tip_link, side + "_link6");
    EXPECT_EQ(arm.base_link, side + "_mount");
    EXPECT_EQ(model.chain(arm.base_link, arm.tip_link).dof(), 6);
  }
  EXPECT_NE(arms[0].tip_link, arms[1].tip_link);
  EXPECT_TRUE(model.proposeArms(7).empty());
}

}  // namespace
}  // namespace sg::robot
