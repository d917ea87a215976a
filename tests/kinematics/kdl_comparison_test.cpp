// Our chains (RobotModel::chain + kin::Chain) against KDL built by kdl_parser from the same
// URDF: tool frame pose, every link frame and the 6×n tool Jacobian at 1000 random
// configurations per arm, to 1e-9. KDL's chain lives in its base link frame, ours in the
// root frame, so KDL's results are mapped through our mount first.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <iostream>

#include "arm_fixtures.h"

namespace sg {
namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = f.p[r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  }
  return t;
}

TEST(KinematicsVsKdl, ToolFramesLinkFramesAndJacobians) {
  std::vector<std::string> skipped;
  const auto cases = test::armCases(skipped);
  for (const auto& s : skipped) std::cout << "[skip] " << s << "\n";
  if (cases.empty()) GTEST_SKIP() << "no robots available";

  std::mt19937 rng(12345);
  int arms_checked = 0;
  std::map<std::filesystem::path, robot::RobotModel> models;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.robot + " arm " + c.arm.name);
    robot::LoadOptions options;
    options.load_meshes = false;
    auto it = models.find(c.urdf);
    if (it == models.end()) it = models.emplace(c.urdf, robot::RobotModel::load(c.urdf, options)).first;
    const robot::RobotModel& model = it->second;
    const kin::Chain chain = model.chain(c.arm.base, c.arm.tip, c.arm.tool);

    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(c.urdf.string(), tree));
    const std::string tool = c.arm.tool.empty() ? c.arm.tip : c.arm.tool;
    KDL::Chain kdl_tool;
    ASSERT_TRUE(tree.getChain(c.arm.base, tool, kdl_tool));
    ASSERT_EQ(static_cast<int>(kdl_tool.getNrOfJoints()), chain.dof());
    // Same joints in the same order.
    int k = 0;
    for (unsigned s = 0; s < kdl_tool.getNrOfSegments(); ++s) {
      if (kdl_tool.getSegment(s).getJoint().getType() != KDL::Joint::None) {
        EXPECT_EQ(kdl_tool.getSegment(s).getJoint().getName(), chain.joints()[static_cast<size_t>(k++)].name);
      }
    }

    // One KDL chain per moving link for the link frames.
    std::vector<KDL::Chain> kdl_links(static_cast<size_t>(chain.dof()));
    for (int j = 0; j < chain.dof(); ++j) ASSERT_TRUE(tree.getChain(c.arm.base, chain.joints()[static_cast<size_t>(j)].link, kdl_links[static_cast<size_t>(j)]));

    KDL::ChainFkSolverPos_recursive fk(kdl_tool);
    KDL::ChainJntToJacSolver jac_solver(kdl_tool);
    kin::ChainPose pose(chain.dof());
    Eigen::MatrixXd jacobian(6, chain.dof());
    const Eigen::Matrix3d mount_rotation = chain.mount().linear();
    double worst_position = 0, worst_rotation = 0, worst_jacobian = 0, worst_link = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      const Eigen::VectorXd q = test::randomConfiguration(chain, rng);
      chain.forward(q, pose);
      chain.tipJacobian(pose, jacobian);

      KDL::JntArray kq(static_cast<unsigned>(chain.dof()));
      for (int j = 0; j < chain.dof(); ++j) kq(static_cast<unsigned>(j)) = q[j];
      KDL::Frame kdl_frame;
      ASSERT_GE(fk.JntToCart(kq, kdl_frame), 0);
      const Eigen::Isometry3d expected = chain.mount() * toEigen(kdl_frame);
      worst_position = std::max(worst_position, (pose.tip.translation() - expected.translation()).norm());
      worst_rotation = std::max(worst_rotation, (pose.tip.linear() - expected.linear()).cwiseAbs().maxCoeff());

      KDL::Jacobian kdl_jacobian(static_cast<unsigned>(chain.dof()));
      ASSERT_GE(jac_solver.JntToJac(kq, kdl_jacobian), 0);
      Eigen::MatrixXd expected_jacobian(6, chain.dof());
      expected_jacobian.topRows<3>() = mount_rotation * kdl_jacobian.data.topRows<3>();
      expected_jacobian.bottomRows<3>() = mount_rotation * kdl_jacobian.data.bottomRows<3>();
      worst_jacobian = std::max(worst_jacobian, (jacobian - expected_jacobian).cwiseAbs().maxCoeff());

      for (int j = 0; j < chain.dof(); ++j) {
        const KDL::Chain& link_chain = kdl_links[static_cast<size_t>(j)];
        KDL::JntArray lq(link_chain.getNrOfJoints());
        for (unsigned m = 0; m < link_chain.getNrOfJoints(); ++m) lq(m) = q[m];
        KDL::Frame link_frame;
        KDL::ChainFkSolverPos_recursive(link_chain).JntToCart(lq, link_frame);
        const Eigen::Isometry3d expected_link = chain.mount() * toEigen(link_frame);
        worst_link = std::max(worst_link, (pose.frames[static_cast<size_t>(j) + 1].matrix() - expected_link.matrix()).cwiseAbs().maxCoeff());
      }
    }
    std::cout << "[measure] " << c.robot << " " << c.arm.name << " (" << chain.dof() << " dof): worst |Δp| " << worst_position
              << " m, |ΔR| " << worst_rotation << ", |ΔJ| " << worst_jacobian << ", link frames " << worst_link << "\n";
    EXPECT_LT(worst_position, 1e-9);
    EXPECT_LT(worst_rotation, 1e-9);
    EXPECT_LT(worst_jacobian, 1e-9);
    EXPECT_LT(worst_link, 1e-9);
    ++arms_checked;
  }
  EXPECT_GT(arms_checked, 0);
}

}  // namespace
}  // namespace sg
