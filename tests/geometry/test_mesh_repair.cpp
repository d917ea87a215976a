// Repair of bad meshes: triangle soups, degenerate and doubled faces, inverted or mixed
// orientation, open shells, several shells, non-manifold edges.
#include <gtest/gtest.h>
#include <random>
#include <memory>
#include <algorithm>

#include "sphereguard/geometry/mesh_repair.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

using test::boxMesh;
using test::unitCube;

// Every triangle with its own three vertices, as STL files store them.
TriangleMesh soup(const TriangleMesh& m) {
  TriangleMesh s;
  for (const auto& t : m.triangles) {
    const int base = static_cast<int>(s.vertices.size());
    for (int k = 0; k < 3; ++k) s.vertices.push_back(m.vertices[t[k]]);
    s.triangles.emplace_back(base, base + 1, base + 2);
  }
  return s;
}

TEST(MeshRepair, SoupWithDegenerateAndDuplicateFacesBecomesClosedCube) {
  TriangleMesh m = soup(unitCube());
  // Corners off by far less than the merge tolerance (1e-9 of the diagonal).
  m.vertices[4] += Eigen::Vector3d(1e-12, -1e-12, 0);
  // A triangle with two coincident corners, and one repeating a face with other vertex copies.
  m.vertices.push_back({0, 0, 0});
  m.vertices.push_back({0, 0, 0});
  m.vertices.push_back({1, 0, 0});
  m.triangles.emplace_back(36, 37, 38);
  m.vertices.push_back(m.vertices[3]);
  m.vertices.push_back(m.vertices[4]);
  m.vertices.push_back(m.vertices[5]);
  m.triangles.emplace_back(39, 40, 41);

  const MeshShape cube = MeshShape::build(m, "soup.stl");
  const RepairReport& r = cube.repair();
  EXPECT_EQ(r.merged_vertices, 42 - 8);
  EXPECT_EQ(r.removed_degenerate, 1);
  EXPECT_EQ(r.removed_duplicate_faces, 1);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.used_convex_hull);
  EXPECT_EQ(r.shells, 1);
  EXPECT_EQ(cube.surface().vertices.size(), 8u);
  EXPECT_EQ(cube.surface().triangles.size(), 12u);
  EXPECT_NEAR(cube.volume(), 1.0, 1e-9);
  EXPECT_NEAR(cube.area(), 6.0, 1e-9);
  EXPECT_FALSE(r.note.empty());
}

TEST(MeshRepair, DistinctCloseVerticesAreNotMerged) {
  // Two boxes 1e-6 apart (above the 1e-9-of-diagonal tolerance) stay two shells.
  const TriangleMesh m = test::merged(boxMesh({0, 0, 0}, {1, 1, 1}), boxMesh({1 + 1e-6, 0, 0}, {2, 1, 1}));
  const MeshShape shape = MeshShape::build(m, "two");
  EXPECT_EQ(shape.repair().merged_vertices, 0);
  EXPECT_EQ(shape.repair().shells, 2);
  EXPECT_TRUE(shape.closed());
  EXPECT_NEAR(shape.volume(), 2.0 - 1e-6, 1e-9);
}

TEST(MeshRepair, InvertedCubeIsTurnedOutward) {
  TriangleMesh m = unitCube();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(meshSignedVolume(m), -1.0, 1e-12);
  const MeshShape cube = MeshShape::build(m, "inverted");
  EXPECT_TRUE(cube.repair().reoriented);
  EXPECT_TRUE(cube.closed());
  EXPECT_NEAR(cube.volume(), 1.0, 1e-12);
  EXPECT_NEAR(meshSignedVolume(cube.surface()), 1.0, 1e-12);
  EXPECT_TRUE(cube.inside({0.5, 0.5, 0.5}));
}

TEST(MeshRepair, MixedOrientationIsMadeConsistent) {
  for (int flipped : {0, 5, 11}) {
    TriangleMesh m = unitCube();
    std::swap(m.triangles[flipped][1], m.triangles[flipped][2]);
    const MeshShape cube = MeshShape::build(m, "mixed");
    EXPECT_TRUE(cube.repair().reoriented);
    EXPECT_TRUE(cube.closed());
    EXPECT_NEAR(cube.volume(), 1.0, 1e-12);
    // Every face normal points away from the center.
    for (const auto& t : cube.surface().triangles) {
      const auto& v = cube.surface().vertices;
      const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
      EXPECT_GT(n.dot((v[t[0]] + v[t[1]] + v[t[2]]) / 3 - Eigen::Vector3d::Constant(0.5)), 0);
    }
  }
}

TEST(MeshRepair, UnfillableOpenShellUsesConvexHull) {
  // Two open-top unit boxes whose rims share a corner: that vertex lies on both holes, so
  // they are not filled, and the inside tests use the hull (a hexagonal prism, volume 3).
  auto lidless = [](const Eigen::Vector3d& min) {
    TriangleMesh m = boxMesh(min, min + Eigen::Vector3d::Ones());
    m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);  // the z = 1 face
    return m;
  };
  const MeshShape open = MeshShape::build(test::merged(lidless({0, 0, 0}), lidless({1, 1, 0})), "open.dae");
  EXPECT_FALSE(open.closed());
  EXPECT_FALSE(open.repair().closed);
  EXPECT_TRUE(open.repair().used_convex_hull);
  EXPECT_STREQ(open.solidKind(), "convex hull");
  EXPECT_NE(open.repair().note.find("convex hull"), std::string::npos) << open.repair().note;
  EXPECT_NEAR(open.volume(), 3.0, 1e-12);
  EXPECT_NEAR(open.area(), 10.0, 1e-12);  // of the surface that must be covered
  EXPECT_NEAR(meshArea(open.solid()), 10.0 + 2 * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(open.inside({0.5, 0.5, 0.5}));
  EXPECT_TRUE(open.inside({0.5, 0.5, 0.99}));
  EXPECT_TRUE(open.inside({0.5, 1.5, 0.5}));  // beside the boxes, inside their hull
  EXPECT_FALSE(open.inside({0.5, 0.5, 1.01}));
  // Unsigned distance is to the open surface (the missing lid is not there), signed to the hull.
  EXPECT_NEAR(open.distanceToSurface({0.5, 0.5, 0.9}), 0.5, 1e-12);
  EXPECT_NEAR(open.signedDistance({0.5, 0.5, 0.9}), -0.1, 1e-12);
}

TEST(MeshRepair, OpenShellAmongClosedShellsIsFilledOnItsOwn) {
  TriangleMesh lidless = boxMesh({2, 0, 0}, {3, 1, 1});
  lidless.triangles.pop_back();
  const TriangleMesh m = test::merged(unitCube(), lidless);
  const MeshShape shape = MeshShape::build(m, "mixed");
  EXPECT_TRUE(shape.closed());
  EXPECT_FALSE(shape.repair().used_convex_hull);
  EXPECT_EQ(shape.repair().filled_holes, 1);
  EXPECT_EQ(shape.repair().shells, 2);
  EXPECT_NEAR(shape.volume(), 2.0, 1e-12);
  EXPECT_FALSE(shape.inside({1.5, 0.5, 0.5}));  // between the boxes: the hull would count it
  EXPECT_TRUE(shape.inside({2.5, 0.5, 0.5}));
}

TEST(MeshRepair, EdgeSharingCubesAreNonManifold) {
  // Two cubes touching along one edge: that edge has four faces.
  const TriangleMesh m = test::merged(unitCube(), boxMesh({1, 1, 0}, {2, 2, 1}));
  const MeshShape shape = MeshShape::build(m, "pinched");
  EXPECT_FALSE(shape.closed());
  EXPECT_TRUE(shape.repair().used_convex_hull);
  EXPECT_NE(shape.repair().note.find("non-manifold"), std::string::npos) << shape.repair().note;
  EXPECT_EQ(shape.repair().shells, 1);
}

TEST(MeshRepair, FaceToFaceBoxesLoseTheirCommonWall) {
  // The two x = 1 walls are the same two triangles, oppositely oriented: both go, and what is
  // left is the closed surface of the 2 x 1 x 1 union.
  const TriangleMesh m = test::merged(unitCube(), boxMesh({1, 0, 0}, {2, 1, 1}));
  const MeshShape shape = MeshShape::build(m, "touching");
  EXPECT_EQ(shape.repair().removed_duplicate_faces, 4);
  EXPECT_TRUE(shape.closed()) << shape.repair().note;
  EXPECT_EQ(shape.repair().shells, 1);
  EXPECT_NEAR(shape.volume(), 2.0, 1e-12);
  EXPECT_NEAR(shape.area(), 10.0, 1e-12);
  EXPECT_TRUE(shape.inside({1.0, 0.5, 0.5}));
  EXPECT_NEAR(shape.distanceToSurface({1.0, 0.5, 0.5}), 0.5, 1e-12);
}

TEST(MeshRepair, OverlappingClosedShellsFormTheirUnion) {
  // Ray parity over both shells at once would call the overlap "outside".
  const TriangleMesh m = test::merged(unitCube(), boxMesh({0.5, 0.25, 0.25}, {1.5, 0.75, 0.75}));
  const MeshShape shape = MeshShape::build(m, "overlap");
  EXPECT_TRUE(shape.closed());
  EXPECT_FALSE(shape.repair().used_convex_hull);
  EXPECT_EQ(shape.repair().shells, 2);
  EXPECT_TRUE(shape.inside({0.75, 0.5, 0.5}));
  EXPECT_TRUE(shape.inside({1.25, 0.5, 0.5}));
  EXPECT_TRUE(shape.inside({0.25, 0.1, 0.1}));
  EXPECT_FALSE(shape.inside({1.25, 0.1, 0.1}));
  // Union volume 1 + 0.5 * 0.25 = 1.125, estimated on the occupancy grid.
  EXPECT_NEAR(shape.volume(), 1.125, 0.002);
}

TEST(MeshRepair, OverlappingCylindersHaveTheUnionVolume) {
  // Coaxial prisms, the thin one rotated so that no faces coincide: the union is the thick one
  // (z in [0, 0.4]) plus the thin one's part above it (z in [0.4, 0.6]).
  const int n = 24;
  const double r_thick = 0.05, r_thin = 0.03;
  Eigen::Isometry3d thin_pose = Eigen::Isometry3d::Identity();
  thin_pose.linear() = Eigen::AngleAxisd(M_PI / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  thin_pose.translation() = Eigen::Vector3d(0, 0, 0.3);
  const TriangleMesh m = test::merged(test::cylinder(r_thick, 0.4, n), test::transformed(test::cylinder(r_thin, 0.3, n), thin_pose));
  const MeshShape shape = MeshShape::build(m, "baxter-like");
  EXPECT_TRUE(shape.closed());
  EXPECT_EQ(shape.repair().shells, 2);
  auto base = [n](double r) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); };
  const double expected = base(r_thick) * 0.4 + base(r_thin) * 0.2;
  EXPECT_NEAR(shape.volume(), expected, 0.002 * expected);
  EXPECT_TRUE(shape.inside({0, 0, 0.35}));
  EXPECT_TRUE(shape.inside({0, 0, 0.55}));
  EXPECT_FALSE(shape.inside({0.04, 0, 0.5}));
  EXPECT_TRUE(shape.inside({0.04, 0, 0.35}));
}

TEST(MeshRepair, RepairMeshReportsShellsAndClosedness) {
  TriangleMesh lidless = boxMesh({2, 0, 0}, {3, 1, 1});
  lidless.triangles.pop_back();
  const RepairedMesh r = repairMesh(test::merged(unitCube(), lidless), 1e-9, "x");
  ASSERT_EQ(r.shell_closed.size(), 2u);
  ASSERT_EQ(r.shell_of_triangle.size(), r.mesh.triangles.size());
  const int first = r.shell_of_triangle.front();
  EXPECT_TRUE(r.shell_closed[first]);
  EXPECT_FALSE(r.shell_closed[1 - first]);
  EXPECT_FALSE(r.report.closed);
}

TEST(ConvexHull, CubeCornersAndDegenerateInputs) {
  std::vector<Eigen::Vector3d> points = unitCube().vertices;
  points.push_back({0.5, 0.5, 0.5});  // interior point, not a hull vertex
  const TriangleMesh hull = convexHull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_NEAR(meshSignedVolume(hull), 1.0, 1e-12);
  EXPECT_NEAR(meshArea(hull), 6.0, 1e-12);
  EXPECT_TRUE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).empty());
  EXPECT_TRUE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.3, 0.2, 0}}).empty());
  EXPECT_TRUE(convexHull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).empty());
}

// The hull's vertex and triangle order depends on the points alone: the same points in
// another order, or after other allocations moved the heap, give the same mesh word for word
// (samples drawn on the hull follow its order, so the fit's result would follow it too).
TEST(ConvexHull, OrderDependsOnThePointsAlone) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i) {
    Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
    points.push_back(p.normalized() * (i % 3 == 0 ? 0.5 : 1.0));  // a third inside
  }
  const TriangleMesh reference = convexHull(points);
  ASSERT_GT(reference.triangles.size(), 100u);
  for (int trial = 0; trial < 4; ++trial) {
    std::shuffle(points.begin(), points.end(), rng);
    std::vector<std::unique_ptr<std::vector<char>>> clutter;  // a different heap for each trial
    for (int k = 0; k < 50 * (trial + 1); ++k) clutter.push_back(std::make_unique<std::vector<char>>(40 + 17 * k));
    const TriangleMesh hull = convexHull(points);
    ASSERT_EQ(hull.vertices.size(), reference.vertices.size());
    ASSERT_EQ(hull.triangles.size(), reference.triangles.size());
    for (size_t i = 0; i < hull.vertices.size(); ++i) EXPECT_EQ(hull.vertices[i], reference.vertices[i]) << i;
    for (size_t i = 0; i < hull.triangles.size(); ++i) EXPECT_EQ(hull.triangles[i], reference.triangles[i]) << i;
  }
  EXPECT_GT(meshSignedVolume(reference), 0.0);  // still outward
}

}  // namespace
}  // namespace sg::geometry
