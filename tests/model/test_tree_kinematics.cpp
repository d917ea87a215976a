// robot::TreeKinematics against the arms' serial chains (kinematics/chain.h, itself checked
// against KDL in tests/kinematics): the same link poses for random joint values, on the demo
// robot and, when the shared robots are there, on Baxter.
#include <gtest/gtest.h>

#include <random>

#include "sphereguard/robot/robot_model.h"
#include "sphereguard/robot/tree_kinematics.h"
#include "support/test_support.h"

namespace {

using namespace sg;

// Largest difference over `samples` random poses between the tree's pose of every chain
// link and the chain's frame for it (rotation entries and metres alike).
double largestChainDifference(const robot::RobotModel& robot, const std::string& base, const std::string& tip,
                              int samples) {
  const robot::TreeKinematics tree(robot);
  const kin::Chain chain = robot.chain(base, tip);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  std::vector<double> q(tree.movableJoints().size());
  Eigen::VectorXd chain_q(chain.dof());
  kin::ChainPose pose(chain.dof());
  std::vector<Eigen::Isometry3d> poses;
  double worst = 0;
  for (int sample = 0; sample < samples; ++sample) {
    for (auto& value : q) value = angle(rng);
    for (int k = 0; k < chain.dof(); ++k) {
      const auto& name = chain.joints()[static_cast<size_t>(k)].name;
      for (size_t i = 0; i < q.size(); ++i)
        if (tree.movableJoints()[i]->name == name) chain_q[k] = q[i];
    }
    tree.poses(q, poses);
    chain.forward(chain_q, pose);
    for (int k = 1; k <= chain.dof(); ++k) {
      const auto& link = chain.joints()[static_cast<size_t>(k - 1)].link;
      const Eigen::Isometry3d& from_tree = poses[tree.indexOf(link)];
      worst = std::max(worst, (from_tree.matrix() - pose.frames[static_cast<size_t>(k)].matrix()).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

TEST(TreeKinematics, AgreesWithTheDemoArmsChains) {
  const robot::RobotModel robot = robot::RobotModel::load(test::demoUrdf());
  EXPECT_LT(largestChainDifference(robot, "torso", "left_link7", 200), 1e-12);
  EXPECT_LT(largestChainDifference(robot, "torso", "right_link7", 200), 1e-12);
}

TEST(TreeKinematics, AgreesWithBaxtersArmChains) {
  const auto robots = test::robotsDir();
  if (!robots) GTEST_SKIP() << "SPHEREGUARD_ROBOTS not set and ../shared/robots absent";
  const robot::RobotModel robot = robot::RobotModel::load(*robots / "baxter/baxter_description/urdf/baxter.urdf");
  EXPECT_LT(largestChainDifference(robot, "torso", "left_hand", 200), 1e-12);
  EXPECT_LT(largestChainDifference(robot, "torso", "right_hand", 200), 1e-12);
}

TEST(TreeKinematics, RootIsIdentityAndIndicesFollowTheLinkOrder) {
  const robot::RobotModel robot = robot::RobotModel::load(test::demoUrdf());
  const robot::TreeKinematics tree(robot);
  for (size_t i = 0; i < robot.links().size(); ++i) EXPECT_EQ(tree.indexOf(robot.links()[i].name), i);
  std::vector<Eigen::Isometry3d> poses;
  tree.poses(std::vector<double>(tree.movableJoints().size(), 0.0), poses);
  ASSERT_EQ(poses.size(), robot.links().size());
  EXPECT_TRUE(poses[0].isApprox(Eigen::Isometry3d::Identity()));
  // Every link at the zero pose is where RobotModel::zeroPose puts it.
  for (size_t i = 0; i < robot.links().size(); ++i)
    EXPECT_LT((poses[i].matrix() - robot.zeroPose(robot.links()[i].name).matrix()).cwiseAbs().maxCoeff(), 1e-12)
        << robot.links()[i].name;
}

}  // namespace
