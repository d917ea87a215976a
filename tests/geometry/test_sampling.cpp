// Surface, interior and exterior sampling: distribution, determinism, placement.
#include <gtest/gtest.h>

#include <array>

#include "sphereguard/geometry/mesh_shape.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

using test::boxMesh;

// Which face of the box [0,a]x[0,b]x[0,c] a surface point lies on (0..5), -1 if none.
int faceOf(const Eigen::Vector3d& p, const Eigen::Vector3d& size) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(p[axis]) < 1e-12) return 2 * axis;
    if (std::abs(p[axis] - size[axis]) < 1e-12) return 2 * axis + 1;
  }
  return -1;
}

TEST(Sampling, SurfaceSamplesAreAreaUniform) {
  const Eigen::Vector3d size(1, 2, 3);  // face areas 6, 6, 3, 3, 2, 2
  const MeshShape box = MeshShape::build(boxMesh(Eigen::Vector3d::Zero(), size), "box");
  const size_t n = 60000;
  const auto samples = box.sampleSurface(n, 42);
  ASSERT_EQ(samples.size(), n);
  std::array<double, 6> counts{};
  for (const auto& p : samples) {
    const int f = faceOf(p, size);
    ASSERT_GE(f, 0) << p.transpose();
    counts[f] += 1;
  }
  const std::array<double, 6> area{6, 6, 3, 3, 2, 2};
  double chi2 = 0;
  for (int f = 0; f < 6; ++f) {
    const double expected = n * area[f] / 22.0;
    chi2 += (counts[f] - expected) * (counts[f] - expected) / expected;
  }
  // 5 degrees of freedom: P(chi2 > 25) is about 1e-4.
  EXPECT_LT(chi2, 25.0);

  // Within one face: the four quadrants of the x = 0 face (2 x 3) get equal shares.
  std::array<double, 4> quadrant{};
  double on_face = 0;
  for (const auto& p : samples)
    if (faceOf(p, size) == 0) {
      quadrant[(p.y() > 1.0) + 2 * (p.z() > 1.5)] += 1;
      on_face += 1;
    }
  double chi2_q = 0;
  for (double q : quadrant) chi2_q += (q - on_face / 4) * (q - on_face / 4) / (on_face / 4);
  EXPECT_LT(chi2_q, 22.0);  // 3 degrees of freedom
}

TEST(Sampling, TriangleSamplesMatchTheCentroidAndSubTriangles) {
  // A tetrahedron: samples on its slanted face split into the four midpoint sub-triangles.
  TriangleMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const MeshShape shape = MeshShape::build(tet, "tet");
  ASSERT_TRUE(shape.closed());
  const auto samples = shape.sampleSurface(80000, 5);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::array<double, 4> parts{};
  double slanted = 0;
  for (const auto& p : samples) {
    if (std::abs(p.sum() - 1.0) > 1e-12) continue;
    slanted += 1;
    sum += p;
    // Sub-triangle: near a corner (one coordinate > 1/2) or the middle one.
    if (p.x() > 0.5) parts[0] += 1;
    else if (p.y() > 0.5) parts[1] += 1;
    else if (p.z() > 0.5) parts[2] += 1;
    else parts[3] += 1;
  }
  // Slanted face area sqrt(3)/2 of total 1.5 + sqrt(3)/2.
  const double share = (std::sqrt(3.0) / 2) / (1.5 + std::sqrt(3.0) / 2);
  EXPECT_NEAR(slanted / samples.size(), share, 0.01);
  EXPECT_TRUE((sum / slanted).isApprox(Eigen::Vector3d::Constant(1.0 / 3), 0.01));
  for (double part : parts) EXPECT_NEAR(part / slanted, 0.25, 0.01);
}

TEST(Sampling, DeterministicForASeedAndDifferentAcrossSeeds) {
  const MeshShape sphere = MeshShape::build(test::icosphere(1, 2), "s");
  EXPECT_EQ(sphere.sampleSurface(500, 9), sphere.sampleSurface(500, 9));
  EXPECT_NE(sphere.sampleSurface(500, 9), sphere.sampleSurface(500, 10));
  EXPECT_EQ(sphere.sampleInterior(300, 9), sphere.sampleInterior(300, 9));
  EXPECT_EQ(sphere.sampleExterior(300, 0.2, 9), sphere.sampleExterior(300, 0.2, 9));
  // Rebuilding the shape does not change the samples either.
  const MeshShape again = MeshShape::build(test::icosphere(1, 2), "s");
  EXPECT_EQ(sphere.sampleSurface(500, 9), again.sampleSurface(500, 9));
}

TEST(Sampling, SurfaceSamplesLieOnTheSurfaceWithOutwardNormals) {
  const MeshShape box = MeshShape::build(boxMesh({-1, -1, -1}, {1, 2, 3}), "box");
  std::vector<Eigen::Vector3d> normals;
  const auto samples = box.sampleSurface(2000, 1, normals);
  ASSERT_EQ(normals.size(), samples.size());
  EXPECT_EQ(samples, box.sampleSurface(2000, 1));
  const Eigen::Vector3d center(0, 0.5, 1);
  for (size_t i = 0; i < samples.size(); ++i) {
    EXPECT_LT(box.distanceToSurface(samples[i]), 1e-12);
    EXPECT_NEAR(normals[i].norm(), 1.0, 1e-12);
    EXPECT_NEAR(normals[i].cwiseAbs().maxCoeff(), 1.0, 1e-12);  // axis aligned
    EXPECT_GT(normals[i].dot(samples[i] - center), 0);
    // A step along the normal leaves the solid, a step against it enters.
    EXPECT_FALSE(box.inside(samples[i] + 1e-6 * normals[i]));
    EXPECT_TRUE(box.inside(samples[i] - 1e-6 * normals[i]));
  }
}

TEST(Sampling, InteriorSamplesAreUniformInside) {
  const double r = 0.5;
  const MeshShape sphere = MeshShape::build(test::icosphere(r, 3, {1, 2, 3}), "s");
  const auto samples = sphere.sampleInterior(20000, 3);
  ASSERT_EQ(samples.size(), 20000u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int inner = 0;
  for (const auto& p : samples) {
    EXPECT_TRUE(sphere.inside(p));
    mean += p;
    if ((p - Eigen::Vector3d(1, 2, 3)).norm() < r / 2) ++inner;
  }
  mean /= samples.size();
  EXPECT_LT((mean - Eigen::Vector3d(1, 2, 3)).norm(), 0.01);
  // The inner ball of half the radius holds 1/8 of the volume (of the polyhedron, ~1/7.95).
  EXPECT_NEAR(static_cast<double>(inner) / samples.size(), 0.125, 0.01);
}

TEST(Sampling, ExteriorSamplesAreOutsideWithinThePadding) {
  const MeshShape box = MeshShape::build(test::unitCube(), "cube");
  const double padding = 0.25;
  const auto samples = box.sampleExterior(5000, padding, 4);
  ASSERT_EQ(samples.size(), 5000u);
  Eigen::AlignedBox3d grown(Eigen::Vector3d::Constant(-padding), Eigen::Vector3d::Constant(1 + padding));
  int near = 0;
  for (const auto& p : samples) {
    EXPECT_FALSE(box.inside(p));
    EXPECT_TRUE(grown.contains(p));
    EXPECT_GT(box.signedDistance(p), 0);
    near += box.distanceToSurface(p) < 0.1;
  }
  EXPECT_GT(near, 0);
}

}  // namespace
}  // namespace sg::geometry
