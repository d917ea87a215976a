#include "sphereguard/common/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "sphereguard/common/error.h"
#include "support/test_support.h"

namespace {

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  sg::test::TempDir dir;
  const auto path = dir.path() / "sub" / "out.yaml";
  sg::writeFileAtomically(path, "hello\n");
  EXPECT_EQ(sg::readFile(path), "hello\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST(AtomicFile, ReplacesPreviousContentWhole) {
  sg::test::TempDir dir;
  const auto path = dir.path() / "out.txt";
  sg::writeFileAtomically(path, std::string(100000, 'a'));
  sg::writeFileAtomically(path, "short");
  EXPECT_EQ(sg::readFile(path), "short");
}

TEST(AtomicFile, FailureKeepsPreviousFileAndNamesIt) {
  if (::geteuid() == 0) {
    // root ignores folder permissions; use a destination that is a folder instead
    sg::test::TempDir dir;
    const auto path = dir.path() / "target";
    std::filesystem::create_directories(path / "inner");
    try {
      sg::writeFileAtomically(path, "x");
      FAIL() << "writing over a non-empty folder must fail";
    } catch (const sg::Error& e) {
      EXPECT_EQ(e.kind(), sg::ErrorKind::Io);
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(std::filesystem::is_directory(path / "inner"));
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      (void)entry;
      ++files;
    }
    EXPECT_EQ(files, 1) << "the temporary file must be removed after a failed rename";
    return;
  }
  sg::test::TempDir dir;
  const auto path = dir.path() / "out.txt";
  sg::writeFileAtomically(path, "previous");
  ::chmod(dir.path().c_str(), 0500);
  EXPECT_THROW(sg::writeFileAtomically(path, "new"), sg::Error);
  ::chmod(dir.path().c_str(), 0700);
  EXPECT_EQ(sg::readFile(path), "previous");
}

TEST(AtomicFile, ReadMissingFileNamesIt) {
  try {
    sg::readFile("/nonexistent/sphereguard/file.yaml");
    FAIL();
  } catch (const sg::Error& e) {
    EXPECT_EQ(e.kind(), sg::ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/sphereguard/file.yaml"), std::string::npos);
  }
}

}  // namespace
