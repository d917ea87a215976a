// libFuzzer target: the mesh loader (robot::readMeshBytes, assimp underneath) on arbitrary
// bytes. The first byte picks the format the bytes claim to be (the extension a URDF's
// mesh file would have), the rest is the file. A problem string is a rejection and fine;
// a crash, an exception or a sanitizer report is a finding, and so is a mesh that loads
// with a NaN vertex or an index out of range (what the loader promises to rule out).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "sphereguard/robot/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The formats sphereguard documents (README): STL, Collada and OBJ.
  static const std::array<std::string, 3> kFormats{"stl", "dae", "obj"};
  if (size == 0) return 0;
  const std::string& format = kFormats[data[0] % kFormats.size()];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const sg::robot::MeshReadResult result = sg::robot::readMeshBytes(bytes, format);
  if (!result.problem.empty()) return 0;
  const auto vertex_count = static_cast<int>(result.mesh.vertices.size());
  if (result.mesh.triangles.empty()) __builtin_trap();
  for (const auto& v : result.mesh.vertices)
    if (!v.allFinite()) __builtin_trap();
  for (const auto& t : result.mesh.triangles)
    if (t.minCoeff() < 0 || t.maxCoeff() >= vertex_count) __builtin_trap();
  return 0;
}
