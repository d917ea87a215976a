// The three real robots end to end: frames of visual vs collision meshes agree (catches
// the Collada up-axis and unit traps), inspect finds their arms, Baxter's two absent meshes
// are reported and nothing else is, and the CLI runs on them.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <numbers>
#include <iostream>
#include <sys/wait.h>

#include "sphereguard/robot/robot_inspection.h"
#include "sphereguard/robot/robot_model.h"
#include "support/test_support.h"
#include "test_urdfs.h"

namespace sg::robot {
namespace {

RobotModel loadTimed(const std::filesystem::path& urdf, const char* name) {
  const auto start = std::chrono::steady_clock::now();
  RobotModel model = RobotModel::load(urdf);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t collision = 0, visual = 0;
  for (const auto& link : model.links()) {
    collision += link.collision.merged.triangles.size();
    visual += link.visual.merged.triangles.size();
  }
  std::cout << "[measure] " << name << ": loaded in " << seconds << " s, " << collision << " collision and " << visual
            << " visual triangles\n";
  ::testing::Test::RecordProperty(std::string(name) + "_load_seconds", std::to_string(seconds));
  return model;
}

TEST(RealRobots, PandaVisualDaeAndCollisionObjFramesAgree) {
  SG_REQUIRE_ROBOT_FILE(urdf, "panda/franka_panda.urdf");
  const RobotModel model = loadTimed(urdf, "panda");
  int compared = 0;
  double worst = 0;
  for (const auto& link : model.links()) {
    if (link.visual.merged.empty() || link.collision.merged.empty()) continue;
    const auto v = link.visual.merged.bounds();
    const auto c = link.collision.merged.bounds();
    const double delta = std::max((v.min() - c.min()).cwiseAbs().maxCoeff(), (v.max() - c.max()).cwiseAbs().maxCoeff());
    std::cout << "[measure] panda " << link.name << ": DAE vs OBJ bounding box max corner delta " << delta * 1000 << " mm\n";
    worst = std::max(worst, delta);
    // The hulls are made from the visual meshes: a frame error (Y-up rotation, mm units)
    // would show as tens of millimetres or a factor of 1000.
    EXPECT_LT(delta, 0.010) << link.name;
    ++compared;
  }
  std::cout << "[measure] panda worst DAE vs OBJ delta " << worst * 1000 << " mm over " << compared << " links\n";
  EXPECT_EQ(compared, 11);  // link0..7, hand, two fingers
}

TEST(RealRobots, BaxterVisualArmMeshesOverlapTheirCollisionCylinders) {
  SG_REQUIRE_ROBOT_FILE(urdf, "baxter/baxter_description/urdf/baxter.urdf");
  const RobotModel model = loadTimed(urdf, "baxter");
  // Baxter hangs the long upper-arm and forearm cylinders on fixed helpers of the *parent*
  // moving link (*_upper_elbow_visual is fixed to *_lower_shoulder: the cylinder is
  // symmetric about the roll joint e0). So compare, at the zero pose in the root frame, each
  // moving link's visual shell with the collision bodies of that link and its parent.
  int compared = 0;
  double worst_share_if_y_up = 1;
  double total_share = 0;
  for (const std::string side : {"left", "right"}) {
    const kin::Chain arm = model.chain(side + "_arm_mount", side + "_wrist");
    for (size_t k = 0; k < arm.joints().size(); ++k) {
      const std::string& link = arm.joints()[k].link;
      const std::string parent = k == 0 ? arm.baseLink() : arm.joints()[k - 1].link;
      Mesh visual, collision;
      visual.append(model.rigidBodyMesh(link, GeometryKind::Visual), model.zeroPose(link));
      collision.append(model.rigidBodyMesh(link, GeometryKind::Collision), model.zeroPose(link));
      collision.append(model.rigidBodyMesh(parent, GeometryKind::Collision), model.zeroPose(parent));
      if (visual.empty() || collision.empty()) continue;
      // Share of the visual shell's vertices within 2 cm of the collision bodies' bounds,
      // for the mesh as loaded and, as a control, for the mesh rotated the way assimp's
      // Y-up conversion of a Z_UP Collada file would turn it (-90° about the link's x).
      const Eigen::AlignedBox3d c = collision.bounds();
      const Eigen::Isometry3d to_link = model.zeroPose(link);
      const Eigen::Isometry3d y_up = to_link * Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX()) * to_link.inverse();
      int near = 0, near_if_y_up = 0;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      Eigen::Vector3d centroid_if_y_up = Eigen::Vector3d::Zero();
      for (const auto& p : visual.vertices) {
        centroid_if_y_up += y_up * p;
        near += c.exteriorDistance(p) < 0.02 ? 1 : 0;
        near_if_y_up += c.exteriorDistance(y_up * p) < 0.02 ? 1 : 0;
        centroid += p;
      }
      centroid /= static_cast<double>(visual.vertices.size());
      centroid_if_y_up /= static_cast<double>(visual.vertices.size());
      const double share = near / static_cast<double>(visual.vertices.size());
      const double share_if_y_up = near_if_y_up / static_cast<double>(visual.vertices.size());
      std::cout << "[measure] baxter " << link << ": " << share * 100 << "% of visual vertices within 2 cm of the collision bounds ("
                << share_if_y_up * 100 << "% if it were turned Y-up), centroid " << c.exteriorDistance(centroid) * 1000
                << " mm outside (" << c.exteriorDistance(centroid_if_y_up) * 1000 << " mm if Y-up)\n";
      // Baxter's cylinders (r = 6 cm) are much thinner than the shoulder shell, hence no
      // high bar per link; but the shell as loaded never fits worse than turned Y-up.
      EXPECT_GT(share, 0.2) << link;
      EXPECT_GE(share, share_if_y_up) << link;
      total_share += share / 14;
      EXPECT_LT(c.exteriorDistance(centroid), 0.005) << link;
      worst_share_if_y_up = std::min(worst_share_if_y_up, share_if_y_up);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 14);
  EXPECT_GT(total_share, 0.8);
  EXPECT_LT(worst_share_if_y_up, 0.1);  // the check would catch the Y-up trap
}

TEST(RealRobots, DualUr10eVisualAndCollisionFramesAgree) {
  SG_REQUIRE_ROBOT_FILE(urdf, "dual_ur10e/dual_ur10e.urdf");
  const RobotModel model = loadTimed(urdf, "dual_ur10e");
  int compared = 0;
  for (const auto& link : model.links()) {
    if (link.visual.merged.empty() || link.collision.merged.empty()) continue;
    const auto v = link.visual.merged.bounds();
    const auto c = link.collision.merged.bounds();
    const double delta = std::max((v.min() - c.min()).cwiseAbs().maxCoeff(), (v.max() - c.max()).cwiseAbs().maxCoeff());
    EXPECT_LT(delta, 0.010) << link.name;
    ++compared;
  }
  EXPECT_EQ(compared, 14);
}

TEST(RealRobots, InspectFindsTheArmsAndReportsBaxtersMissingMeshes) {
  SG_REQUIRE_ROBOT_FILE(baxter_urdf, "baxter/baxter_description/urdf/baxter.urdf");
  SG_REQUIRE_ROBOT_FILE(panda_urdf, "panda/franka_panda.urdf");
  SG_REQUIRE_ROBOT_FILE(ur_urdf, "dual_ur10e/dual_ur10e.urdf");

  const RobotModel baxter = RobotModel::load(baxter_urdf);
  const RobotInspection b = inspectRobot(baxter, GeometryKind::Visual);
  EXPECT_TRUE(b.arms_proposed);
  ASSERT_EQ(b.arms.size(), 2u);
  EXPECT_EQ(b.arms[0].spec.name, "left");
  EXPECT_EQ(b.arms[0].spec.tip, "left_wrist");
  EXPECT_EQ(b.arms[0].dof, 7);
  EXPECT_EQ(b.arms[1].spec.name, "right");
  EXPECT_EQ(b.arms[1].dof, 7);
  ASSERT_EQ(b.errors.size(), 2u);
  EXPECT_NE(b.errors[0].find("link 'torso' visual[0]: mesh file"), std::string::npos) << b.errors[0];
  EXPECT_NE(b.errors[0].find("meshes/torso/base_link.DAE does not exist"), std::string::npos) << b.errors[0];
  EXPECT_NE(b.errors[1].find("meshes/base/PEDESTAL.DAE does not exist"), std::string::npos) << b.errors[1];
  const std::string text = formatInspection(baxter, b);
  EXPECT_NE(text.find("right_upper_elbow_visual"), std::string::npos);
  EXPECT_NE(text.find("proposed automatically"), std::string::npos);
  EXPECT_NE(text.find("Not loaded (2)"), std::string::npos);

  const RobotInspection p = inspectRobot(RobotModel::load(panda_urdf), GeometryKind::Collision);
  ASSERT_EQ(p.arms.size(), 1u);
  EXPECT_EQ(p.arms[0].dof, 7);
  EXPECT_EQ(p.arms[0].spec.tip, "panda_link7");  // the fingers' prismatic joints are not arm joints
  EXPECT_TRUE(p.errors.empty());
  for (const auto& link : p.links) EXPECT_TRUE(link.topology.closed()) << link.link;  // the OBJ hulls are closed

  const RobotModel ur = RobotModel::load(ur_urdf);
  const RobotInspection u = inspectRobot(ur, GeometryKind::Collision);
  ASSERT_EQ(u.arms.size(), 2u);
  EXPECT_EQ(u.arms[0].dof, 6);
  EXPECT_EQ(u.arms[1].dof, 6);
  EXPECT_EQ(u.arms[0].spec.tip, "wrist_3_link");  // base_link sits at +y: left
  EXPECT_TRUE(u.errors.empty());
  for (const auto& link : u.links) {
    EXPECT_TRUE(link.topology.closed()) << link.link;
    EXPECT_GT(link.topology.signed_volume, 0) << link.link;
  }
}

#ifdef SPHEREGUARD_BINARY_DIR
// Runs the built `sphereguard` (skips when it has not been built), returns exit code and stdout.
std::pair<int, std::string> runCli(const std::string& args) {
  const std::string command = std::string(SPHEREGUARD_BINARY_DIR) + "/sphereguard " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(RealRobots, InspectCliSmoke) {
  if (!std::filesystem::exists(std::string(SPHEREGUARD_BINARY_DIR) + "/sphereguard")) GTEST_SKIP() << "sphereguard not built";
  SG_REQUIRE_ROBOT_FILE(urdf, "baxter/baxter_description/urdf/baxter.urdf");
  auto [code, out] = runCli("inspect '" + urdf.string() + "' --config '" + (test::sourceDir() / "configs/baxter.yaml").string() +
                            "' --geometry visual");
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("(from config)"), std::string::npos) << out;
  EXPECT_NE(out.find("warning: 2 geometry element(s)"), std::string::npos) << out;

  test::TempDir dir;
  const auto bad = test::writeText(dir.path() / "bad.urdf", "<robot name='x'><link name='a'/><link name='b'/></robot>");
  auto [bad_code, bad_out] = runCli("inspect '" + bad.string() + "'");
  EXPECT_EQ(bad_code, 3) << bad_out;
  EXPECT_NE(bad_out.find("two roots"), std::string::npos) << bad_out;
}
#endif

}  // namespace
}  // namespace sg::robot
