// 'sphereguard make-demo-robot' end to end: the binary writes the committed demo robot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sphereguard/common/atomic_file.h"
#include "support/test_support.h"

namespace sg::test {
namespace {

namespace fs = std::filesystem;

fs::path binary() { return fs::path(SPHEREGUARD_BINARY_DIR) / "sphereguard"; }

int run(const std::string& arguments, const fs::path& log) {
  const std::string command = "'" + binary().string() + "' " + arguments + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(MakeDemoRobotCommand, WritesTheCommittedRobotAndSaysWhat) {
  ASSERT_TRUE(fs::exists(binary())) << binary() << " is not built";
  TempDir tmp;
  const fs::path out = tmp.path() / "robot";
  ASSERT_EQ(run("make-demo-robot --out '" + out.string() + "'", tmp.path() / "log.txt"), 0)
      << readFile(tmp.path() / "log.txt");
  const std::string log = readFile(tmp.path() / "log.txt");
  EXPECT_NE(log.find("demo_dual_arm.urdf"), std::string::npos) << log;
  EXPECT_NE(log.find("left_link7.stl"), std::string::npos) << log;
  const fs::path committed = sourceDir() / "meshes/demo_dual_arm";
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const fs::path relative = fs::relative(entry.path(), out);
    ASSERT_TRUE(fs::exists(committed / relative)) << relative;
    EXPECT_TRUE(readFile(entry.path()) == readFile(committed / relative)) << relative;
  }
  EXPECT_EQ(files, 20);
}

TEST(MakeDemoRobotCommand, HelpNamesTheOption) {
  ASSERT_TRUE(fs::exists(binary())) << binary() << " is not built";
  TempDir tmp;
  ASSERT_EQ(run("make-demo-robot --help", tmp.path() / "log.txt"), 0);
  EXPECT_NE(readFile(tmp.path() / "log.txt").find("--out"), std::string::npos);
}

TEST(MakeDemoRobotCommand, UnwritableOutputIsAnIoError) {
  ASSERT_TRUE(fs::exists(binary())) << binary() << " is not built";
  TempDir tmp;
  const fs::path blocker = tmp.path() / "file";
  std::ofstream(blocker) << "not a folder";
  EXPECT_EQ(run("make-demo-robot --out '" + (blocker / "robot").string() + "'", tmp.path() / "log.txt"), 10)
      << readFile(tmp.path() / "log.txt");
}

}  // namespace
}  // namespace sg::test
