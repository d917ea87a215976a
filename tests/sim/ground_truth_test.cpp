// The mesh ground truth against analytic distances and against brute force over all pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphereguard/sim/mesh_ground_truth.h"
#include "sim_fixtures.h"

namespace sg::sim {
namespace {

using test::boxMesh;
using test::sphereMesh;
using test::translation;

TEST(MeshDistance, SeparatedBoxesAlongOneAxis) {
  const auto a = boxMesh({0.1, 0.2, 0.3});
  const auto b = boxMesh({0.05, 0.05, 0.05});
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0.5, 0, 0)), 0.35, 1e-9);
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0, -0.8, 0)), 0.55, 1e-9);
}

TEST(MeshDistance, DiagonalBoxesCornerToCorner) {
  const auto a = boxMesh({0.1, 0.2, 0.3});
  const auto b = boxMesh({0.05, 0.05, 0.05});
  // Per-axis gaps 0.35, 0.15, 0.05 → the corner-to-corner distance.
  const double expected = std::sqrt(0.35 * 0.35 + 0.15 * 0.15 + 0.05 * 0.05);
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0.5, 0.4, 0.4)), expected, 1e-9);
}

TEST(MeshDistance, RotatedCubeEdgeTowardFace) {
  const auto a = boxMesh({0.1, 0.2, 0.3});
  const auto b = boxMesh({0.05, 0.05, 0.05});
  Eigen::Isometry3d pose = translation(0.5, 0, 0);
  pose.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The cube's vertical edge points at the face x = 0.1, at 0.05·√2 from its center.
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, pose), 0.5 - 0.05 * std::sqrt(2.0) - 0.1, 1e-9);
}

TEST(MeshDistance, OverlappingBoxesAreZero) {
  const auto a = boxMesh({0.1, 0.2, 0.3});
  const auto b = boxMesh({0.05, 0.05, 0.05});
  EXPECT_EQ(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0.12, 0, 0)), 0.0);
  // Exactly touching faces.
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0.15, 0, 0)), 0.0, 1e-9);
}

TEST(MeshDistance, SpheresMatchAnalyticDistance) {
  const auto a = sphereMesh(0.1);
  const auto b = sphereMesh(0.05);
  // Both meshes have a vertex on the x axis at their equator: exactly the analytic value.
  EXPECT_NEAR(MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(0.3, 0, 0)), 0.15, 1e-9);
  // In a generic direction the inscribed polyhedra are at most their sagitta farther apart.
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, 3).normalized();
  const Eigen::Vector3d c = 0.3 * dir;
  const double d = MeshGroundTruth::distance(a, translation(0, 0, 0), b, translation(c.x(), c.y(), c.z()));
  const double sagitta = (0.1 + 0.05) * (1 - std::cos(M_PI / 24)) * 2;
  EXPECT_GE(d, 0.15 - 1e-9);
  EXPECT_LE(d, 0.15 + sagitta);
}

// Two arms of boxes: the pruned minimum equals the minimum over every pair.
TEST(MeshGroundTruth, MinimumEqualsBruteForce) {
  const config::ControlModel model = test::makeTestModel(0.5);
  std::vector<ArmBody> bodies;
  for (int a = 0; a < 2; ++a)
    for (int k = 1; k <= 7; ++k) {
      ArmBody body;
      body.arm = a;
      body.frame = k;
      body.link = model.arms[a].chain.joints()[k - 1].link;
      body.mesh = boxMesh({0.03, 0.04, 0.07}, {0, 0, 0.07});
      bodies.push_back(body);
    }
  const MeshGroundTruth truth(bodies);
  ASSERT_EQ(truth.pairCount(), 49u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> joint(-2.0, 2.0);
  int close = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::array<kin::ChainPose, 2> pose{kin::ChainPose(7), kin::ChainPose(7)};
    for (int a = 0; a < 2; ++a) {
      Eigen::VectorXd q(7);
      for (int k = 0; k < 7; ++k) q[k] = joint(rng);
      model.arms[a].chain.forward(q, pose[a]);
    }
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& x : bodies)
      for (const auto& y : bodies)
        if (x.arm == 0 && y.arm == 1)
          brute = std::min(brute, MeshGroundTruth::distance(x.mesh, pose[0].frames[x.frame], y.mesh,
                                                            pose[1].frames[y.frame]));
    const MeshDistance d = truth.minimumDistance(pose[0], pose[1]);
    EXPECT_NEAR(d.distance, brute, 1e-9) << "trial " << trial;
    EXPECT_EQ(d.collision, brute <= 0);
    if (brute < 0.05) ++close;
    if (!d.collision) {
      EXPECT_NEAR((d.point_a - d.point_b).norm(), d.distance, 1e-6);
    }
    // The cheap bound never exceeds the distance; a cutoff above the distance changes
    // nothing, one at or below it gives +inf, and a tiny one still finds every contact.
    EXPECT_LE(truth.lowerBound(pose[0], pose[1]), brute + 1e-12) << "trial " << trial;
    EXPECT_NEAR(truth.minimumDistance(pose[0], pose[1], brute + 1e-3).distance, brute, 1e-9) << "trial " << trial;
    if (brute > 0) {
      EXPECT_EQ(truth.minimumDistance(pose[0], pose[1], brute).distance, std::numeric_limits<double>::infinity());
      EXPECT_EQ(truth.minimumDistance(pose[0], pose[1], 0.5 * brute).distance, std::numeric_limits<double>::infinity());
    }
    EXPECT_EQ(truth.minimumDistance(pose[0], pose[1], 1e-9).collision, brute <= 0) << "trial " << trial;
  }
  EXPECT_GT(close, 0) << "the trials should include near and touching configurations";
}

}  // namespace
}  // namespace sg::sim
