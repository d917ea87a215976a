#include "sphereguard/common/error.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

TEST(Error, OneLineMessageNamesFileAndElement) {
  const sg::Error e(sg::ErrorKind::Urdf, "robot.urdf", "joint 'j1'", "parent link 'x' does not exist");
  EXPECT_STREQ(e.what(), "robot.urdf: joint 'j1': parent link 'x' does not exist");
  EXPECT_EQ(e.kind(), sg::ErrorKind::Urdf);
  const sg::Error bare(sg::ErrorKind::Io, "out.yaml", "", "cannot write");
  EXPECT_STREQ(bare.what(), "out.yaml: cannot write");
}

// Exit codes are the CLI's (tests/reliability checks them per kind through the command); the
// library's kinds only need distinct names, which messages and --help print.
TEST(Error, EveryKindHasADistinctName) {
  std::set<std::string> names;
  for (const sg::ErrorKind kind : sg::allErrorKinds()) {
    const std::string name(sg::errorKindName(kind));
    EXPECT_FALSE(name.empty());
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(sg::allErrorKinds().front(), sg::ErrorKind::Usage);
  EXPECT_EQ(sg::allErrorKinds().back(), sg::ErrorKind::Internal);
}

}  // namespace
