// Links that are one mesh moved: the rigid motion is recovered exactly, and a mirror image,
// a bent vertex or another triangle list is not taken for a copy.
#include <gtest/gtest.h>

#include <cmath>

#include "sphereguard/fit/congruence.h"
#include "test_meshes.h"

namespace sg::fit {
namespace {

geometry::TriangleMesh moved(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& motion) {
  geometry::TriangleMesh out = mesh;
  for (auto& v : out.vertices) v = motion * v;
  return out;
}

Eigen::Isometry3d someMotion() {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(0.1, -0.25, 0.04);
  return motion;
}

TEST(Congruence, RecoversTheRigidMotion) {
  // A box with one corner pulled out: no symmetry left to make the answer ambiguous.
  geometry::TriangleMesh lopsided = test::boxMesh(Eigen::Vector3d(0.01, 0.02, 0.03));
  lopsided.vertices[0] += Eigen::Vector3d(0.004, 0.001, 0.002);
  const Eigen::Isometry3d motion = someMotion();
  const auto found = congruentTransform(lopsided, moved(lopsided, motion), 1e-9);
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(found->matrix().isApprox(motion.matrix(), 1e-9));
  EXPECT_NEAR(found->linear().determinant(), 1.0, 1e-12);
}

TEST(Congruence, RefusesMirrorImagesBentVerticesAndOtherMeshes) {
  geometry::TriangleMesh mesh = test::boxMesh(Eigen::Vector3d(0.01, 0.02, 0.03));
  mesh.vertices[0] += Eigen::Vector3d(0.004, 0.001, 0.002);
  Eigen::Isometry3d mirror = Eigen::Isometry3d::Identity();
  mirror.linear() = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  EXPECT_FALSE(congruentTransform(mesh, moved(mesh, mirror), 1e-6).has_value());

  geometry::TriangleMesh bent = moved(mesh, someMotion());
  bent.vertices[3] += Eigen::Vector3d(0, 0, 1e-4);
  EXPECT_FALSE(congruentTransform(mesh, bent, 1e-6).has_value());
  EXPECT_TRUE(congruentTransform(mesh, bent, 1e-3).has_value());  // within a looser tolerance

  geometry::TriangleMesh reordered = mesh;
  std::swap(reordered.triangles[0], reordered.triangles[1]);
  EXPECT_FALSE(congruentTransform(mesh, reordered, 1e-6).has_value());
  EXPECT_FALSE(congruentTransform(mesh, test::boxMesh(Eigen::Vector3d(0.01, 0.02, 0.03)), 1e-6).has_value());
}

}  // namespace
}  // namespace sg::fit
