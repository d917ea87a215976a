// The marks of the link figure on a box whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "sphereguard/geometry/mesh_shape.h"
#include "sphereguard/report/link_findings.h"

namespace sg::report {
namespace {

geometry::TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * size.x(), (i & 2 ? 1 : -1) * size.y(),
                                               (i & 4 ? 1 : -1) * size.z()));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(LinkFindings, WorstGapIsNearACorner) {
  const auto shape = geometry::MeshShape::build(boxMesh({0.2, 0.1, 0.1}), "box");
  // One sphere of radius 0.05 at the centre: corners at sqrt(0.1² + 0.05² + 0.05²) = 0.1225 m
  // leave a gap of 0.0725 m, the largest on the surface.
  const LinkFindings f = findLinkFindings(shape, {{Eigen::Vector3d::Zero(), 0.05}});
  EXPECT_TRUE(f.uncovered());
  EXPECT_LE(f.worst_gap, std::sqrt(0.015) - 0.05 + 1e-9);
  EXPECT_GT(f.worst_gap, std::sqrt(0.015) - 0.05 - 0.004);
  EXPECT_NEAR(std::abs(f.worst_gap_point.x()), 0.1, 0.01);
}

TEST(LinkFindings, ProtrusionOfTheCapBeyondTheFaces) {
  const auto shape = geometry::MeshShape::build(boxMesh({0.4, 0.1, 0.1}), "box");
  // Sphere 0 (r = 0.08 at the centre) sticks out of the ±y and ±z faces by 0.03 m; sphere 1
  // (r = 0.04 at x = 0.15) stays inside the box's half-height of 0.05.
  const LinkFindings f =
      findLinkFindings(shape, {{Eigen::Vector3d::Zero(), 0.08}, {Eigen::Vector3d(0.15, 0, 0), 0.04}});
  EXPECT_EQ(f.most_protruding, 0);
  EXPECT_NEAR(f.protrusion, 0.03, 0.0015);
  EXPECT_NEAR(f.protrusion_point.norm(), 0.08, 1e-9);
  EXPECT_NEAR((f.protrusion_point - f.protrusion_foot).norm(), f.protrusion, 1e-6);
  // Per sphere: the first one's cap reaches the farthest, the second stays inside.
  ASSERT_EQ(f.sphere_protrusion.size(), 2u);
  EXPECT_DOUBLE_EQ(f.sphere_protrusion[0], f.protrusion);
  EXPECT_LE(f.sphere_protrusion[1], 1e-9);
}

TEST(LinkFindings, CoveredAndTightSetHasNoMarks) {
  const auto shape = geometry::MeshShape::build(boxMesh({0.1, 0.1, 0.1}), "box");
  // The circumscribed sphere covers everything; it protrudes (it must), but no gap remains.
  const LinkFindings f = findLinkFindings(shape, {{Eigen::Vector3d::Zero(), std::sqrt(3.0) * 0.05 + 1e-6}});
  EXPECT_FALSE(f.uncovered());
  EXPECT_EQ(f.most_protruding, 0);
}

}  // namespace
}  // namespace sg::report
