#pragma once
// Turns the mesh filename written in a URDF into a file path, the way ROS tools do:
// - package://PKG/rest: PKG from the explicit map (--package-dir PKG=DIR) first, then a
//   folder named PKG found by walking up from the URDF's folder (a checked-out
//   description package: .../baxter_description/urdf/baxter.urdf), then ROS_PACKAGE_PATH
//   (each entry being PKG itself, or holding PKG as a direct child);
// - file:///abs/path: that path;
// - anything else: relative to the URDF's folder (absolute paths stay as they are).
#include <filesystem>
#include <map>
#include <string>

namespace sg::robot {

struct ResolvedUri {
  std::filesystem::path path;  // empty when a package could not be found
  std::string error;           // why not ("" when resolved)
};

ResolvedUri resolveMeshUri(const std::string& uri, const std::filesystem::path& urdf_dir,
                           const std::map<std::string, std::filesystem::path>& package_dirs);

}  // namespace sg::robot
