#pragma once
// Reads a mesh file (STL, Collada DAE, OBJ, and whatever else assimp reads) into one
// triangle mesh in the file's own coordinates, as ROS tools (rviz, MoveIt) show it:
// - the node hierarchy's transforms are applied (a DAE's parts sit where its scene puts them);
// - Collada <unit meter="..."> is applied (a file in millimetres comes out in metres);
// - the file's up axis is NOT applied: assimp would rotate a Z_UP Collada file to Y-up,
//   but URDF meshes are authored in the link's axes, and rviz ignores <up_axis> too.
// Throws sg::Error(Mesh) naming the file when it is missing, unreadable, unsupported,
// has no triangles, or has non-finite vertices.
#include <filesystem>
#include <string>
#include <string_view>

#include "sphereguard/robot/mesh.h"

namespace sg::robot {

Mesh loadMeshFile(const std::filesystem::path& path);

// The same without throwing: `problem` says what is wrong ("does not exist", "contains no
// triangles", ...) so the caller can prefix it with the URDF element that asked for it.
struct MeshReadResult {
  Mesh mesh;
  std::string problem;  // "" when the mesh loaded
};
MeshReadResult readMeshFile(const std::filesystem::path& path);

// The same from a file's bytes in memory; `format` is the extension it would have, without
// the dot ("stl", "obj", "dae"). readMeshFile reads the file and comes here: side files
// (an OBJ's .mtl, textures) are never opened, since only the positions matter.
MeshReadResult readMeshBytes(std::string_view bytes, const std::string& format);

}  // namespace sg::robot
