// Closest point on a triangle, triangle/box overlap and the BVH, against brute force.
#include <gtest/gtest.h>

#include <random>

#include "sphereguard/geometry/triangle_queries.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

TEST(TriangleQueries, ClosestPointOnTriangleRegions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle({0.2, 0.2, 5}, a, b, c).isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-1, -1, 1}, a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle({3, -1, 0}, a, b, c).isApprox(b));
  EXPECT_TRUE(closestPointOnTriangle({0.5, -2, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-3, 0.25, 0}, a, b, c).isApprox(Eigen::Vector3d(0, 0.25, 0)));
  // Degenerate: collinear corners behave like the segment they span.
  const Eigen::Vector3d q = closestPointOnTriangle({0.5, 1, 0}, a, b, Eigen::Vector3d(2, 0, 0));
  EXPECT_TRUE(q.isApprox(Eigen::Vector3d(0.5, 0, 0))) << q.transpose();
  EXPECT_TRUE(closestPointOnTriangle({0.5, 1, 0}, a, a, a).isApprox(a));
}

// Independent reference: the minimum over a dense barycentric grid refined around the best.
TEST(TriangleQueries, ClosestPointMatchesDenseSearch) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p = 2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q = closestPointOnTriangle(p, a, b, c);
    double best = 1e9;
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double s = static_cast<double>(i) / n, t = static_cast<double>(j) / n;
        best = std::min(best, (a + s * (b - a) + t * (c - a) - p).norm());
      }
    EXPECT_LE((q - p).norm(), best + 1e-12);
    EXPECT_GE((q - p).norm(), best - 0.02);  // the grid's own resolution
  }
}

TEST(TriangleQueries, TriangleBoxOverlap) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_TRUE(triangleIntersectsBox({0.5, 0.5, 0.5}, {5, 5, 5}, {5, 6, 5}, box));      // corner inside
  EXPECT_TRUE(triangleIntersectsBox({-5, -5, 0.5}, {5, -5, 0.5}, {0, 10, 0.5}, box));  // slab through
  EXPECT_FALSE(triangleIntersectsBox({-5, -5, 1.5}, {5, -5, 1.5}, {0, 10, 1.5}, box));  // above
  EXPECT_TRUE(triangleIntersectsBox({-5, -5, 1}, {5, -5, 1}, {0, 10, 1}, box));         // on the top face
  // Bounding boxes overlap but the triangle passes beside the corner (only the edge axes see it).
  EXPECT_FALSE(triangleIntersectsBox({0.8, 3, 0.5}, {3, 0.8, 0.5}, {3, 3, 0.5}, box));
  // A big triangle in the plane x+y+z = 1.5, centroid at the box center.
  EXPECT_TRUE(triangleIntersectsBox({4.5, -1.5, -1.5}, {-1.5, 4.5, -1.5}, {-1.5, -1.5, 4.5}, box));
  EXPECT_FALSE(triangleIntersectsBox({4, 0, 0}, {0, 4, 0}, {0, 0, 4}, box));  // plane x+y+z=4 misses
  EXPECT_TRUE(triangleIntersectsBox({3, 0, 0}, {0, 3, 0}, {0, 0, 3}, box));   // touches corner (1,1,1)
}

TEST(TriangleBvh, NearestMatchesBruteForce) {
  const TriangleMesh mesh = test::merged(test::icosphere(0.5, 3, {0.2, 0, 0}), test::cylinder(0.1, 2, 17));
  const TriangleBvh bvh(mesh);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.5, 2.5);
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d p(u(rng) * 0.5, u(rng) * 0.5, u(rng));
    double best = 1e300;
    for (const auto& t : mesh.triangles)
      best = std::min(best, (closestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) - p)
                                .squaredNorm());
    const auto nearest = bvh.nearest(p);
    ASSERT_GE(nearest.triangle, 0);
    EXPECT_DOUBLE_EQ(nearest.squared_distance, best);
    EXPECT_NEAR((nearest.point - p).squaredNorm(), best, 1e-15);
  }
  EXPECT_TRUE(TriangleBvh().empty());
  EXPECT_EQ(TriangleBvh().nearest({0, 0, 0}).triangle, -1);
}

}  // namespace
}  // namespace sg::geometry
