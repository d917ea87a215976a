// Chain::pointJacobian against central finite differences of forward kinematics, for random
// points on random links of every arm; and a hand-computed planar two-link arm.
#include <gtest/gtest.h>

#include <iostream>

#include "arm_fixtures.h"
#include "sphereguard/kinematics/chain.h"

namespace sg {
namespace {

TEST(PointJacobian, PlanarTwoLinkArmByHand) {
  // Two revolute joints about z, links of 1 m and 0.5 m along x.
  std::vector<kin::ChainJoint> joints(2);
  joints[0].name = "j1";
  joints[0].link = "l1";
  joints[0].lower = -3;
  joints[0].upper = 3;
  joints[1] = joints[0];
  joints[1].name = "j2";
  joints[1].link = "l2";
  joints[1].origin.translation() = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.translation() = Eigen::Vector3d(0.5, 0, 0);
  const kin::Chain chain("base", Eigen::Isometry3d::Identity(), joints, "l2", tip);
  kin::ChainPose pose(2);
  const double a = 0.3, b = -0.7;
  chain.forward(Eigen::Vector2d(a, b), pose);
  const Eigen::Vector3d p(std::cos(a) + 0.5 * std::cos(a + b), std::sin(a) + 0.5 * std::sin(a + b), 0);
  EXPECT_TRUE(pose.tip.translation().isApprox(p, 1e-14));
  Eigen::MatrixXd j(3, 2);
  chain.pointJacobian(pose, 2, p, j);
  Eigen::MatrixXd expected(3, 2);
  expected << -p.y(), -0.5 * std::sin(a + b), p.x(), 0.5 * std::cos(a + b), 0, 0;
  EXPECT_TRUE(j.isApprox(expected, 1e-14)) << j;
}

TEST(PointJacobian, MatchesCentralDifferencesOnEveryArm) {
  std::vector<std::string> skipped;
  const auto cases = test::armCases(skipped);
  for (const auto& s : skipped) std::cout << "[skip] " << s << "\n";
  if (cases.empty()) GTEST_SKIP() << "no robots available";
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  const double h = 1e-6;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.robot + " arm " + c.arm.name);
    robot::LoadOptions options;
    options.load_meshes = false;
    const auto model = robot::RobotModel::load(c.urdf, options);
    const kin::Chain chain = model.chain(c.arm.base, c.arm.tip, c.arm.tool);
    kin::ChainPose pose(chain.dof()), shifted(chain.dof());
    double worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = test::randomConfiguration(chain, rng);
      const int frame = std::uniform_int_distribution<int>(1, chain.dof())(rng);
      const Eigen::Vector3d local(offset(rng), offset(rng), offset(rng));
      chain.forward(q, pose);
      const Eigen::Vector3d point = pose.frames[static_cast<size_t>(frame)] * local;
      Eigen::MatrixXd jacobian(3, frame);
      chain.pointJacobian(pose, frame, point, jacobian);
      for (int k = 0; k < chain.dof(); ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        chain.forward(qp, shifted);
        const Eigen::Vector3d pp = shifted.frames[static_cast<size_t>(frame)] * local;
        chain.forward(qm, shifted);
        const Eigen::Vector3d pm = shifted.frames[static_cast<size_t>(frame)] * local;
        const Eigen::Vector3d numeric = (pp - pm) / (2 * h);
        // Joints after the point's link do not move it.
        const Eigen::Vector3d analytic = k < frame ? Eigen::Vector3d(jacobian.col(k)) : Eigen::Vector3d::Zero();
        worst = std::max(worst, (numeric - analytic).cwiseAbs().maxCoeff());
      }
    }
    std::cout << "[measure] " << c.robot << " " << c.arm.name << ": point Jacobian vs central differences worst " << worst << "\n";
    EXPECT_LT(worst, 1e-6);
  }
}

}  // namespace
}  // namespace sg
