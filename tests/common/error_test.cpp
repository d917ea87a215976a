#include "common/error.h"

#include <gtest/gtest.h>

#include <set>

namespace {

TEST(Error, OneLineMessageNamesFileAndElement) {
  const sg::Error e(sg::ErrorKind::Urdf, "robot.urdf", "joint 'j1'", "parent link 'x' does not exist");
  EXPECT_STREQ(e.what(), "robot.urdf: joint 'j1': parent link 'x' does not exist");
  EXPECT_EQ(e.exitCode(), 3);
}

TEST(Error, EveryKindHasADistinctExitCodeListedInTheTable) {
  const std::string table = sg::exitCodeTable();
  std::set<int> codes;
  for (auto kind : {sg::ErrorKind::Usage, sg::ErrorKind::Urdf, sg::ErrorKind::Mesh, sg::ErrorKind::Geometry,
                    sg::ErrorKind::Arm, sg::ErrorKind::RobotConfig, sg::ErrorKind::ControlYaml,
                    sg::ErrorKind::HashMismatch, sg::ErrorKind::Io, sg::ErrorKind::Fit, sg::ErrorKind::Validation,
                    sg::ErrorKind::Internal}) {
    const int code = static_cast<int>(kind);
    EXPECT_TRUE(codes.insert(code).second) << code;
    EXPECT_NE(code, 0);
    EXPECT_NE(code, 1);
    EXPECT_NE(table.find(std::string(sg::errorKindName(kind))), std::string::npos);
  }
}

}  // namespace
