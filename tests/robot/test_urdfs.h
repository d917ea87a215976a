#pragma once
// Small URDFs written into a TempDir, shared by the robot tests.
#include <filesystem>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>

namespace sg::test {

inline std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A binary-free ASCII STL of the unit tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), outward.
inline std::string tetrahedronStl() {
  return "solid tet\n"
         "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
         "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
         "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
         "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
         "endsolid tet\n";
}

// A binary STL of one triangle whose third vertex has a NaN x coordinate (text formats
// cannot carry NaN through assimp's number parser; binary floats can).
inline std::string nanTriangleBinaryStl() {
  std::string bytes(80, ' ');
  auto put_u32 = [&](uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
  auto put_f32 = [&](float v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
  put_u32(1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float v : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, nan, 1.f, 0.f}) put_f32(v);
  bytes.append(2, '\0');
  return bytes;
}

}  // namespace sg::test
