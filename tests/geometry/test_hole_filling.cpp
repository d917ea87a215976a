// Open surfaces closed by filling their holes, against shapes whose volume is known by hand,
// and the cases where filling must give up and leave the convex hull to the inside tests.
#include <gtest/gtest.h>

#include <cmath>

#include "sphereguard/common/error.h"
#include "sphereguard/geometry/hole_filling.h"
#include "sphereguard/geometry/mesh_repair.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "mesh_builders.h"

namespace sg::geometry {
namespace {

// Drops the triangles whose three vertices all have z == level (a cap of an axis-aligned shape).
TriangleMesh withoutCap(TriangleMesh mesh, double level) {
  std::vector<Eigen::Vector3i> kept;
  for (const auto& t : mesh.triangles) {
    bool on_cap = true;
    for (int k = 0; k < 3; ++k) on_cap = on_cap && std::abs(mesh.vertices[t[k]].z() - level) < 1e-12;
    if (!on_cap) kept.push_back(t);
  }
  mesh.triangles = kept;
  return mesh;
}

// A prism over the L-shaped polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), z in [0, 1]: area 3,
// volume 3; its convex hull has volume 3.5. Caps are fans from the reflex corner (1,1).
TriangleMesh lPrism() {
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  TriangleMesh m;
  for (const auto& p : xy) m.vertices.emplace_back(p[0], p[1], 0);
  for (const auto& p : xy) m.vertices.emplace_back(p[0], p[1], 1);
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.triangles.emplace_back(i, j, 6 + j);
    m.triangles.emplace_back(i, 6 + j, 6 + i);
  }
  const int fan[4][2] = {{4, 5}, {5, 0}, {0, 1}, {1, 2}};  // around the reflex corner 3
  for (const auto& f : fan) {
    m.triangles.emplace_back(3, f[1], f[0]);          // bottom, seen from below
    m.triangles.emplace_back(9, 6 + f[0], 6 + f[1]);  // top
  }
  return m;
}

TEST(HoleFilling, OpenBoxIsClosedWithItsOwnVolume) {
  const TriangleMesh open = withoutCap(test::boxMesh({0, 0, 0}, {0.2, 0.12, 0.08}), 0.08);
  ASSERT_EQ(open.triangles.size(), 10u);
  const MeshShape shape = MeshShape::build(open, "open_box");
  EXPECT_TRUE(shape.closed());
  EXPECT_FALSE(shape.repair().used_convex_hull);
  EXPECT_STREQ(shape.solidKind(), "holes filled");
  EXPECT_EQ(shape.repair().filled_holes, 1);
  EXPECT_NEAR(shape.repair().filled_area, 0.2 * 0.12, 1e-12);
  EXPECT_NEAR(shape.volume(), 0.2 * 0.12 * 0.08, 1e-12);
  EXPECT_NEAR(shape.area(), 2 * (0.2 * 0.12 + 0.2 * 0.08 + 0.12 * 0.08), 1e-12);  // the lid is covered too
  EXPECT_NE(shape.repair().note.find("closed by filling 1 hole"), std::string::npos) << shape.repair().note;
}

TEST(HoleFilling, ConcaveOpenShapeKeepsItsNotchOutside) {
  const MeshShape closed = MeshShape::build(lPrism(), "l_closed");
  ASSERT_TRUE(closed.closed());
  ASSERT_NEAR(closed.volume(), 3.0, 1e-12);
  const MeshShape open = MeshShape::build(withoutCap(lPrism(), 1.0), "l_open");
  EXPECT_STREQ(open.solidKind(), "holes filled");
  EXPECT_NEAR(open.volume(), 3.0, 1e-12);  // the hull would give 3.5
  EXPECT_FALSE(open.inside({1.4, 1.4, 0.5}));  // in the notch: inside the hull, outside the L
  EXPECT_TRUE(open.inside({0.5, 1.5, 0.5}));
}

TEST(HoleFilling, TubeGetsBothEndsFilled) {
  const int n = 24;
  const TriangleMesh tube = withoutCap(withoutCap(test::cylinder(0.05, 0.3, n), 0.0), 0.3);
  const MeshShape shape = MeshShape::build(tube, "tube");
  EXPECT_STREQ(shape.solidKind(), "holes filled");
  EXPECT_EQ(shape.repair().filled_holes, 2);
  const double polygon_area = 0.5 * n * 0.05 * 0.05 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(shape.volume(), polygon_area * 0.3, 1e-12);
  EXPECT_NEAR(shape.repair().filled_area, 2 * polygon_area, 1e-12);
}

TEST(HoleFilling, GivesUpOnNonManifoldEdgesAndTouchingHoles) {
  // A fin on an edge of an open box: three faces on one edge.
  TriangleMesh finned = withoutCap(test::boxMesh({0, 0, 0}, {1, 1, 1}), 1.0);
  finned.vertices.emplace_back(0.5, -1.0, -1.0);
  finned.triangles.emplace_back(0, 1, static_cast<int>(finned.vertices.size()) - 1);
  const HoleFilling fin = fillHoles(finned);
  EXPECT_EQ(fin.holes, 0);
  EXPECT_NE(fin.failure.find("more than two faces"), std::string::npos) << fin.failure;
  const MeshShape fin_shape = MeshShape::build(finned, "finned");
  EXPECT_STREQ(fin_shape.solidKind(), "convex hull");
  EXPECT_NE(fin_shape.repair().note.find("more than two faces"), std::string::npos) << fin_shape.repair().note;

  // Two open-top boxes that share one corner of their rims: one vertex on two holes.
  const TriangleMesh bowtie = test::merged(withoutCap(test::boxMesh({0, 0, 0}, {1, 1, 1}), 1.0),
                                           withoutCap(test::boxMesh({1, 1, 0}, {2, 2, 1}), 1.0));
  const MeshShape bowtie_shape = MeshShape::build(bowtie, "bowtie");
  EXPECT_STREQ(bowtie_shape.solidKind(), "convex hull");
  EXPECT_NE(bowtie_shape.repair().note.find("more than one hole"), std::string::npos) << bowtie_shape.repair().note;
}

TEST(HoleFilling, ThinSkinKeepsItsHull) {
  // A cup whose wall has both faces modelled (outer box [0,1]^3, inner box 0.02 thinner, joined
  // at the rim), with a triangular window cut through the wall: filling the two window holes
  // gives a watertight wall of 9.7% of the hull's volume. That is a cover, not the body.
  auto cut = [](TriangleMesh box) {
    for (int index : {8, 3, 2}) box.triangles.erase(box.triangles.begin() + index);  // window, top
    return box;
  };
  TriangleMesh cup = test::merged(cut(test::boxMesh({0, 0, 0}, {1, 1, 1})),
                                  cut(test::boxMesh({0.02, 0.02, 0.02}, {0.98, 0.98, 1})));
  const int ring[4] = {4, 5, 7, 6};  // the top corners in order around the rim
  for (int k = 0; k < 4; ++k) {
    const int a = ring[k], b = ring[(k + 1) % 4];
    cup.triangles.emplace_back(a, b, b + 8);
    cup.triangles.emplace_back(a, b + 8, a + 8);
  }
  const HoleFilling filled = fillHoles(repairMesh(cup, 1e-9, "cover.dae").mesh);  // oriented first, as build() does
  EXPECT_EQ(filled.holes, 2) << filled.failure;
  const MeshShape shape = MeshShape::build(cup, "cover.dae");
  EXPECT_STREQ(shape.solidKind(), "convex hull");
  EXPECT_NEAR(shape.volume(), 1.0, 1e-12);
  EXPECT_NE(shape.repair().note.find("thin wall (10%"), std::string::npos) << shape.repair().note;
}

TEST(HoleFilling, ClosedAndFlatInputs) {
  EXPECT_EQ(fillHoles(test::unitCube()).failure, "no holes");
  EXPECT_STREQ(MeshShape::build(test::unitCube(), "cube").solidKind(), "closed");
  // A single square: its "lid" is itself, the two cancel, and there is no volume to fit.
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_THROW(MeshShape::build(flat, "flat"), Error);
}

}  // namespace
}  // namespace sg::geometry
