// The source hash: stable, sensitive to the URDF and to every mesh, and checkable later.
#include <gtest/gtest.h>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/common/sha256.h"
#include "sphereguard/config/source_hash.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

struct SmallRobot {
  sg::test::TempDir dir;
  fs::path urdf, mesh_a, mesh_b;
  SmallRobot() {
    urdf = dir.path() / "robot.urdf";
    mesh_a = dir.path() / "meshes" / "b_link.stl";
    mesh_b = dir.path() / "meshes" / "a_link.stl";
    sg::writeFileAtomically(urdf, "<robot name=\"r\"><link name=\"a\"/></robot>\n");
    sg::writeFileAtomically(mesh_a, "solid b\nendsolid b\n");
    sg::writeFileAtomically(mesh_b, "solid a\nendsolid a\n");
  }
};

TEST(SourceHash, IsTheHashOfTheSha256sumManifest) {
  SmallRobot robot;
  const auto files = sg::config::hashSourceFiles(robot.urdf, {robot.mesh_a, robot.mesh_b, robot.mesh_a});
  // URDF first, then the others sorted, duplicates removed.
  ASSERT_EQ(files.relative_paths, (std::vector<std::string>{"robot.urdf", "meshes/a_link.stl", "meshes/b_link.stl"}));
  const std::string manifest = sg::sha256HexOfFile(robot.urdf) + "  robot.urdf\n" + sg::sha256HexOfFile(robot.mesh_b) +
                               "  meshes/a_link.stl\n" + sg::sha256HexOfFile(robot.mesh_a) + "  meshes/b_link.stl\n";
  EXPECT_EQ(files.hash, "sha256:" + sg::sha256Hex(manifest));
  // Order of the given files does not matter.
  EXPECT_EQ(sg::config::hashSourceFiles(robot.urdf, {robot.mesh_b, robot.mesh_a}).hash, files.hash);
}

TEST(SourceHash, ChangedMeshGivesAWarningAndStrictModeThrows) {
  SmallRobot robot;
  const auto files = sg::config::hashSourceFiles(robot.urdf, {robot.mesh_a, robot.mesh_b});
  sg::config::ControlDocument model;
  model.urdf = robot.urdf.string();
  model.source_hash = files.hash;
  model.source_files = files.relative_paths;
  EXPECT_FALSE(sg::config::checkSourceHash(model).has_value());
  EXPECT_NO_THROW(sg::config::requireSourceHash(model));

  sg::writeFileAtomically(robot.mesh_b, "solid a\n  facet\nendsolid a\n");
  const auto warning = sg::config::checkSourceHash(model);
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("mismatch"), std::string::npos) << *warning;
  EXPECT_NE(warning->find(files.hash), std::string::npos) << *warning;
  try {
    sg::config::requireSourceHash(model);
    FAIL();
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::HashMismatch);
  }
}

TEST(SourceHash, OverrideUrdfMovedWithItsMeshesStillMatches) {
  SmallRobot robot;
  const auto files = sg::config::hashSourceFiles(robot.urdf, {robot.mesh_a, robot.mesh_b});
  sg::config::ControlDocument model;
  model.urdf = "/nonexistent/robot.urdf";
  model.source_hash = files.hash;
  model.source_files = files.relative_paths;
  EXPECT_TRUE(sg::config::checkSourceHash(model).has_value());  // recorded path is gone
  sg::test::TempDir elsewhere;
  fs::copy(robot.dir.path(), elsewhere.path(), fs::copy_options::recursive);
  EXPECT_FALSE(sg::config::checkSourceHash(model, elsewhere.path() / "robot.urdf").has_value());
  // A change of the URDF itself is noticed too.
  sg::writeFileAtomically(elsewhere.path() / "robot.urdf", "<robot name=\"r\"><link name=\"b\"/></robot>\n");
  EXPECT_TRUE(sg::config::checkSourceHash(model, elsewhere.path() / "robot.urdf").has_value());
}

TEST(SourceHash, MissingMeshAndMissingHashAreWarnings) {
  SmallRobot robot;
  const auto files = sg::config::hashSourceFiles(robot.urdf, {robot.mesh_a});
  sg::config::ControlDocument model;
  model.urdf = robot.urdf.string();
  model.source_hash = files.hash;
  model.source_files = files.relative_paths;
  fs::remove(robot.mesh_a);
  const auto warning = sg::config::checkSourceHash(model);
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("missing"), std::string::npos) << *warning;
  model.source_hash.clear();
  EXPECT_TRUE(sg::config::checkSourceHash(model).has_value());
}

}  // namespace
