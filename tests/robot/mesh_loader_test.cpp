// Mesh files through assimp: Collada units and up axis as ROS shows them, node transforms,
// OBJ and STL, and the errors for files that cannot be used.
#include <gtest/gtest.h>

#include "sphereguard/common/error.h"
#include "sphereguard/robot/mesh_loader.h"
#include "sphereguard/robot/mesh_topology.h"
#include "support/test_support.h"
#include "test_urdfs.h"

namespace sg::robot {
namespace {

// One triangle (0,0,0) (100,0,0) (0,0,200) in a node translated by 10 along x, in a Z_UP
// file measured in millimetres. ROS shows it in metres, axes unchanged:
// (0.01,0,0) (0.11,0,0) (0.01,0,0.2). assimp's default would turn z into y.
std::string colladaTriangle(const std::string& unit, const std::string& up) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>)" + unit + "<up_axis>" + up + R"(</up_axis></asset>
  <library_geometries><geometry id="g" name="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 100 0 0 0 0 200</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>
      <param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="outer" name="outer">
    <matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>
    <node id="inner" name="inner"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#g"/></node>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

TEST(MeshLoader, ColladaKeepsZUpAxesAndAppliesUnitAndNodeTransforms) {
  test::TempDir dir;
  const auto file = test::writeText(dir.path() / "tri.dae", colladaTriangle(R"(<unit name="millimeter" meter="0.001"/>)", "Z_UP"));
  const Mesh mesh = loadMeshFile(file);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  const auto box = mesh.bounds();
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(0.01, 0, 0), 1e-6)) << box.min().transpose();
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(0.11, 0, 0.2), 1e-6)) << box.max().transpose();
}

TEST(MeshLoader, ColladaYUpIsNotRotatedEither) {
  test::TempDir dir;
  const auto file = test::writeText(dir.path() / "tri.dae", colladaTriangle(R"(<unit name="meter" meter="1"/>)", "Y_UP"));
  const auto box = loadMeshFile(file).bounds();
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(110, 0, 200), 1e-6)) << box.max().transpose();
}

TEST(MeshLoader, ObjAndStl) {
  test::TempDir dir;
  const auto stl = test::writeText(dir.path() / "tet.stl", test::tetrahedronStl());
  const Mesh tet = loadMeshFile(stl);
  const MeshTopology topo = analyzeTopology(tet);
  EXPECT_TRUE(topo.closed());
  EXPECT_NEAR(topo.signed_volume, 1.0 / 6.0, 1e-7);

  // A quad face is triangulated; faces are kept in their winding.
  const auto obj = test::writeText(dir.path() / "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const Mesh quad = loadMeshFile(obj);
  ASSERT_EQ(quad.triangles.size(), 2u);
  for (const auto& t : quad.triangles) {
    const Eigen::Vector3d n = (quad.vertices[t[1]] - quad.vertices[t[0]]).cross(quad.vertices[t[2]] - quad.vertices[t[0]]);
    EXPECT_GT(n.z(), 0);
  }
}

TEST(MeshLoader, ErrorsNameTheFile) {
  test::TempDir dir;
  const auto missing = dir.path() / "missing.stl";
  try {
    (void)loadMeshFile(missing);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Mesh);
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
  EXPECT_NE(readMeshFile(test::writeText(dir.path() / "x.unknownext", "abc")).problem.find("unsupported"), std::string::npos);
  EXPECT_FALSE(readMeshFile(test::writeText(dir.path() / "bad.dae", "<COLLADA><broken")).problem.empty());
  EXPECT_NE(readMeshFile(test::writeText(dir.path() / "nan.stl", test::nanTriangleBinaryStl())).problem.find("non-finite"),
            std::string::npos);
  EXPECT_TRUE(readMeshFile(test::writeText(dir.path() / "ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")).problem.empty());
}

}  // namespace
}  // namespace sg::robot
