// sphereUnionVolume against analytic sphere volumes, lenses and cube corners.
#include <gtest/gtest.h>

#include "sphereguard/geometry/mesh_shape.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

double ballVolume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

TEST(SphereUnionVolume, SphereInsideCubeHasNoOutsidePart) {
  const MeshShape cube = MeshShape::build(test::unitCube(), "cube");
  const UnionVolume v = sphereUnionVolume(cube, {{0.5, 0.5, 0.5}}, {0.3}, 400000, 1);
  EXPECT_NEAR(v.union_volume, ballVolume(0.3), 0.003 * ballVolume(0.3));
  EXPECT_DOUBLE_EQ(v.outside_volume, 0.0);
  EXPECT_DOUBLE_EQ(v.inside_volume, v.union_volume);
}

TEST(SphereUnionVolume, UnitSphereOnACubeCorner) {
  const MeshShape cube = MeshShape::build(test::unitCube(), "cube");
  const UnionVolume v = sphereUnionVolume(cube, {{0, 0, 0}}, {1.0}, 1000000, 2);
  EXPECT_NEAR(v.union_volume, ballVolume(1), 0.002 * ballVolume(1));
  EXPECT_NEAR(v.inside_volume, M_PI / 6, 0.003 * M_PI / 6);
  EXPECT_NEAR(v.outside_volume, ballVolume(1) - M_PI / 6, 0.002 * ballVolume(1));
  EXPECT_NEAR(v.inside_volume + v.outside_volume, v.union_volume, 1e-12);
}

TEST(SphereUnionVolume, OverlappingSpheresCountTheLensOnce) {
  const MeshShape cube = MeshShape::build(test::boxMesh({-5, -5, -5}, {5, 5, 5}), "big");
  const double r = 0.4, d = 0.5;
  const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  const double expected = 2 * ballVolume(r) - lens;
  const UnionVolume v = sphereUnionVolume(cube, {{0, 0, 0}, {d, 0, 0}, {0.1, 0, 0}}, {r, r, 0.05}, 500000, 3);
  EXPECT_NEAR(v.union_volume, expected, 0.003 * expected);
  EXPECT_DOUBLE_EQ(v.outside_volume, 0.0);
  // Disjoint spheres add up, partly outside a cube that holds only one of them.
  const MeshShape small = MeshShape::build(test::boxMesh({-1, -1, -1}, {1, 1, 1}), "small");
  const UnionVolume w = sphereUnionVolume(small, {{0, 0, 0}, {3, 0, 0}}, {0.5, 0.25}, 500000, 4);
  EXPECT_NEAR(w.union_volume, ballVolume(0.5) + ballVolume(0.25), 0.005 * ballVolume(0.5));
  EXPECT_NEAR(w.outside_volume, ballVolume(0.25), 0.01 * ballVolume(0.25));
}

TEST(SphereUnionVolume, DeterministicAndEmptyCases) {
  const MeshShape cube = MeshShape::build(test::unitCube(), "cube");
  const UnionVolume a = sphereUnionVolume(cube, {{0.9, 0.9, 0.9}}, {0.3}, 50000, 7);
  const UnionVolume b = sphereUnionVolume(cube, {{0.9, 0.9, 0.9}}, {0.3}, 50000, 7);
  EXPECT_EQ(a.union_volume, b.union_volume);
  EXPECT_EQ(a.inside_volume, b.inside_volume);
  EXPECT_GT(a.outside_volume, 0.0);
  const UnionVolume none = sphereUnionVolume(cube, {}, {}, 1000, 7);
  EXPECT_EQ(none.union_volume, 0.0);
  EXPECT_THROW(sphereUnionVolume(cube, {{0, 0, 0}}, {}, 1000, 7), std::exception);
}

}  // namespace
}  // namespace sg::geometry
