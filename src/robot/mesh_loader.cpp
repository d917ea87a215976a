#include "robot/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <system_error>

#include "common/error.h"

namespace sg::robot {

namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return e;
}

// Appends the triangles of `node` and its children with the accumulated node transform.
// The root's own transform carries the Collada unit scale (assimp puts it there), so it is
// part of the product like any other node's.
void collectNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent_transform, Mesh& out) {
  const Eigen::Matrix4d transform = parent_transform * toEigen(node.mTransformation);
  const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d translation = transform.topRightCorner<3, 1>();
  // A mirroring node transform (negative determinant) turns the triangles inside out:
  // swap two corners to keep them counter-clockwise seen from outside.
  const bool mirrored = linear.determinant() < 0;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back(linear * Eigen::Vector3d(p.x, p.y, p.z) + translation);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by the triangulation
      Eigen::Vector3i tri(static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                          static_cast<int>(face.mIndices[2]));
      if (mirrored) std::swap(tri[1], tri[2]);
      out.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collectNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

MeshReadResult readMeshFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return {{}, "does not exist"};
  if (!std::filesystem::is_regular_file(path, ec)) return {{}, "is not a regular file"};

  Assimp::Importer importer;
  if (!importer.IsExtensionSupported(path.extension().string()))
    return {{}, "has an unsupported format '" + path.extension().string() + "' (STL, DAE, OBJ and other assimp formats work)"};
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Drop normals, colours and texture coordinates before joining vertices: only positions
  // matter here, and they would otherwise keep a vertex per face corner.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(file, 0);
  if (scene == nullptr || scene->mRootNode == nullptr)
    return {{}, std::string("cannot be read (corrupt?): ") + importer.GetErrorString()};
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
    return {{}, std::string("cannot be processed: ") + importer.GetErrorString()};

  MeshReadResult result;
  collectNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), result.mesh);
  if (result.mesh.triangles.empty()) return {{}, "contains no triangles"};
  for (const auto& v : result.mesh.vertices)
    if (!v.allFinite()) return {{}, "has non-finite (NaN or infinite) vertex coordinates"};
  return result;
}

Mesh loadMeshFile(const std::filesystem::path& path) {
  MeshReadResult result = readMeshFile(path);
  if (!result.problem.empty()) throw Error(ErrorKind::Mesh, path.string(), "mesh", result.problem);
  return std::move(result.mesh);
}

}  // namespace sg::robot
