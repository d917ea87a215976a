#include "sphereguard/robot/mesh_loader.h"

#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

#include "sphereguard/common/error.h"

namespace sg::robot {

namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

// Appends the triangles of `node` and its children with the accumulated node transform.
// The root's own transform carries the Collada unit scale (assimp puts it there), so it is
// part of the product like any other node's. Returns a problem ("" when fine): assimp does
// not validate a corrupt file's indices unless asked, so they are checked here.
std::string collectNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent_transform, int depth,
                        Mesh& out) {
  // A node tree this deep is a corrupt (or hostile) file, not a robot part.
  if (depth > 256) return "has a node hierarchy deeper than 256 levels (corrupt?)";
  const Eigen::Matrix4d transform = parent_transform * toEigen(node.mTransformation);
  const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = transform.topRightCorner<3, 1>();
  // A mirroring node transform (negative determinant) turns the triangles inside out:
  // swap two corners to keep them counter-clockwise seen from outside.
  const bool mirrored = linear.determinant() < 0;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes) return "has a node naming a mesh that does not exist (corrupt?)";
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back(linear * Eigen::Vector3d(p.x, p.y, p.z) + translation);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the triangulation
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices) return "has a face with an out-of-range vertex index (corrupt?)";
      Eigen::Vector3i tri(static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                          static_cast<int>(face.mIndices[2]));
      if (mirrored) std::swap(tri[1], tri[2]);
      out.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    std::string problem = collectNode(scene, *node.mChildren[c], transform, depth + 1, out);
    if (!problem.empty()) return problem;
  }
  return "";
}

void configureImporter(Assimp::Importer& importer) {
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Drop normals, colours and texture coordinates before joining vertices: only positions
  // matter here, and they would otherwise keep a vertex per face corner.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
}

// assimp's complaint on one line (it may quote the internal file name, which holds a '\n').
std::string assimpError(const Assimp::Importer& importer) {
  std::string text = importer.GetErrorString();
  std::replace_if(text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

// What a file and a buffer share once assimp has imported the scene (or failed to).
MeshReadResult meshOfScene(Assimp::Importer& importer, const aiScene* scene) {
  if (scene == nullptr || scene->mRootNode == nullptr)
    return {{}, std::string("cannot be read (corrupt?): ") + assimpError(importer)};
  // A scene without meshes (a Collada file of empty nodes) comes back "incomplete", with a
  // made-up skeleton mesh of the node tree in place of the missing geometry.
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) return {{}, "contains no triangles (no geometry in the file)"};
  // Before post-processing: joining vertices would silently merge or drop NaN corners.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
      const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return {{}, "has non-finite (NaN or infinite) vertex coordinates"};
    }
  scene = importer.ApplyPostProcessing(aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    return {{}, std::string("cannot be processed: ") + assimpError(importer)};

  MeshReadResult result;
  if (std::string problem = collectNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), 0, result.mesh);
      !problem.empty())
    return {{}, problem};
  if (result.mesh.triangles.empty()) return {{}, "contains no triangles"};
  for (const auto& v : result.mesh.vertices)
    if (!v.allFinite()) return {{}, "has non-finite (NaN or infinite) vertex coordinates"};
  return result;
}

std::string unsupported(const std::string& extension) {
  return "has an unsupported format '" + extension + "' (STL, DAE, OBJ and other assimp formats work)";
}

// Serves assimp the one file being read, from memory, and nothing else: only the positions
// in that file matter, so side files (an OBJ's .mtl, textures, Collada references) are never
// opened. That is also a defence: assimp 5.2's MTL parser writes through a null material on
// "map_Kd" before any "newmtl" (found by fuzz/mesh_fuzzer.cpp), and its ReadFileFromMemory
// even hands an OBJ's own bytes to that parser as the fallback .mtl.
class SingleFileIOSystem : public Assimp::IOSystem {
 public:
  SingleFileIOSystem(std::string name, std::string_view bytes) : name_(std::move(name)), bytes_(bytes) {}
  bool Exists(const char* file) const override { return file != nullptr && name_ == file; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (!Exists(file) || mode == nullptr || mode[0] != 'r') return nullptr;
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(bytes_.data()), bytes_.size());
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::string name_;
  std::string_view bytes_;
};

// Two checks of a Collada file's raw text for what hangs or crashes assimp 5.2 (both found
// by fuzz/mesh_fuzzer.cpp); such files are corrupt, so say so before assimp sees them.
// Its data arrays are read with their "count" attribute taken for granted: a <float_array>
// without one is a null dereference inside assimp.
std::string colladaArrayCountProblem(std::string_view text) {
  for (const char* tag : {"<float_array", "<int_array", "<bool_array", "<Name_array", "<IDREF_array"}) {
    for (size_t at = text.find(tag); at != std::string_view::npos; at = text.find(tag, at + 1)) {
      const size_t end = text.find('>', at);
      const std::string_view open = text.substr(at, end == std::string_view::npos ? text.npos : end - at);
      if (open.find(" count=") == std::string_view::npos && open.find("\tcount=") == std::string_view::npos &&
          open.find("\ncount=") == std::string_view::npos) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
        return "cannot be read (corrupt?): line " + std::to_string(line) + ": " + std::string(tag) + "> has no count";
      }
    }
  }
  return "";
}

// Its <p> index lists are read by a loop that stops only at the end of the text and does
// not advance over a character other than a digit, sign or blank: one stray letter makes it
// append indices until memory runs out. (A <p> written with character references, &#49;,
// is refused too.)
std::string colladaIndexListProblem(std::string_view text) {
  for (size_t at = text.find("<p"); at != std::string_view::npos; at = text.find("<p", at + 2)) {
    const size_t after = at + 2;
    if (after >= text.size()) break;
    const char c = text[after];
    if (c != '>' && c != ' ' && c != '\t' && c != '\r' && c != '\n' && c != '/') continue;  // <polylist>, <param>...
    const size_t open_end = text.find('>', after);
    if (open_end == std::string_view::npos || text[open_end - 1] == '/') continue;  // <p/> holds nothing
    const size_t close = text.find('<', open_end + 1);
    const std::string_view content = text.substr(open_end + 1, close == std::string_view::npos ? text.npos : close - open_end - 1);
    for (const char v : content)
      if (!((v >= '0' && v <= '9') || v == '-' || v == '+' || v == ' ' || v == '\t' || v == '\r' || v == '\n')) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
        return "cannot be read (corrupt?): line " + std::to_string(line) + ": a <p> index list holds '" +
               std::string(1, v) + "', not only integers";
      }
  }
  return "";
}

// The bytes of a file of the given extension (".stl") through assimp.
MeshReadResult importBytes(std::string_view bytes, const std::string& extension) {
  Assimp::Importer importer;
  if (!importer.IsExtensionSupported(extension)) return {{}, unsupported(extension)};
  if (bytes.empty()) return {{}, "is empty"};
  std::string lower = extension;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == ".dae")
    for (auto check : {colladaIndexListProblem, colladaArrayCountProblem})
      if (std::string problem = check(bytes); !problem.empty()) return {{}, problem};
  configureImporter(importer);
  // A name no reference inside a file can spell (OBJ's "mtllib" stops at the line end):
  // else "mtllib mesh.obj" would hand the file to the MTL parser again (fuzz/mesh_fuzzer).
  const std::string name = "mesh\n" + extension;
  importer.SetIOHandler(new SingleFileIOSystem(name, bytes));  // the importer owns and deletes it
  return meshOfScene(importer, importer.ReadFile(name, 0));
}

}  // namespace

MeshReadResult readMeshFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {{}, "does not exist"};
  if (!std::filesystem::is_regular_file(path, ec)) return {{}, "is not a regular file"};
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) return {{}, "cannot be read"};
  return importBytes(bytes, path.extension().string());
}

MeshReadResult readMeshBytes(std::string_view bytes, const std::string& format) { return importBytes(bytes, "." + format); }

Mesh loadMeshFile(const std::filesystem::path& path) {
  MeshReadResult result = readMeshFile(path);
  if (!result.problem.empty()) throw Error(ErrorKind::Mesh, path.string(), "mesh", result.problem);
  return std::move(result.mesh);
}

}  // namespace sg::robot
