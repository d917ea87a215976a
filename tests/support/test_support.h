#pragma once
// Helpers shared by the tests: the real robots of SPHEREGUARD_ROBOTS and temporary folders.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

namespace sg::test {

// The folder of real robots (env SPHEREGUARD_ROBOTS), or nullopt when it is not there.
inline std::optional<std::filesystem::path> robotsDir() {
  const char* env = std::getenv("SPHEREGUARD_ROBOTS");
  if (env == nullptr || *env == '\0') return std::nullopt;
  std::filesystem::path dir(env);
  if (!std::filesystem::is_directory(dir)) return std::nullopt;
  return std::filesystem::absolute(dir);
}

// Path of a file of the real robots, or skip the test with a message when absent.
#define SG_REQUIRE_ROBOT_FILE(var, relative)                                                            \
  std::filesystem::path var;                                                                             \
  do {                                                                                                   \
    auto sg_dir_ = ::sg::test::robotsDir();                                                              \
    if (!sg_dir_) GTEST_SKIP() << "SPHEREGUARD_ROBOTS is not set or not a folder: skipping real-robot test"; \
    var = *sg_dir_ / (relative);                                                                         \
    if (!std::filesystem::exists(var)) GTEST_SKIP() << var << " does not exist: skipping";              \
  } while (0)

inline std::filesystem::path sourceDir() { return SPHEREGUARD_SOURCE_DIR; }
inline std::filesystem::path demoUrdf() { return sourceDir() / "meshes/demo_dual_arm/demo_dual_arm.urdf"; }

// A fresh temporary folder, removed when the object goes away.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("sphereguard-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace sg::test
