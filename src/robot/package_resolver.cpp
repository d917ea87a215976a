#include "sphereguard/robot/package_resolver.h"

#include <cstdlib>
#include <optional>
#include <sstream>
#include <system_error>

namespace sg::robot {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> findPackage(const std::string& package, const fs::path& urdf_dir,
                                    const std::map<std::string, fs::path>& package_dirs) {
  if (auto it = package_dirs.find(package); it != package_dirs.end()) return it->second;
  std::error_code ec;
  for (fs::path dir = fs::absolute(urdf_dir, ec); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package && fs::is_directory(dir, ec)) return dir;
    if (fs::is_directory(dir / package, ec)) return dir / package;
    if (dir == dir.parent_path()) break;
  }
  if (const char* ros_path = std::getenv("ROS_PACKAGE_PATH"); ros_path != nullptr) {
    std::stringstream entries(ros_path);
    std::string entry;
    while (std::getline(entries, entry, ':')) {
      if (entry.empty()) continue;
      const fs::path dir(entry);
      if (dir.filename() == package && fs::is_directory(dir, ec)) return dir;
      if (fs::is_directory(dir / package, ec)) return dir / package;
    }
  }
  return std::nullopt;
}

}  // namespace

ResolvedUri resolveMeshUri(const std::string& uri, const fs::path& urdf_dir,
                           const std::map<std::string, fs::path>& package_dirs) {
  static const std::string package_scheme = "package://";
  static const std::string file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (package.empty()) return {{}, "mesh URI '" + uri + "' names no package"};
    auto dir = findPackage(package, urdf_dir, package_dirs);
    if (!dir)
      return {{},
              "package '" + package + "' of '" + uri +
                  "' not found (no folder of that name above the URDF, not in ROS_PACKAGE_PATH; pass --package-dir " +
                  package + "=DIR)"};
    return {(*dir / inside).lexically_normal(), ""};
  }
  if (uri.rfind(file_scheme, 0) == 0) return {fs::path(uri.substr(file_scheme.size())).lexically_normal(), ""};
  const fs::path path(uri);
  if (path.is_absolute()) return {path.lexically_normal(), ""};
  return {(urdf_dir / path).lexically_normal(), ""};
}

}  // namespace sg::robot
