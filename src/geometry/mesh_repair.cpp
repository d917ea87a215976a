#include "sphereguard/geometry/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "sphereguard/common/error.h"

namespace sg::geometry {

namespace {

// Maps every vertex to the first earlier vertex within `tolerance` (hash grid of cell size
// tolerance, 27 neighbour cells), so coincident STL corners become one shared vertex.
std::vector<int> mergeVertices(const std::vector<Eigen::Vector3d>& vertices, double tolerance,
                               std::vector<Eigen::Vector3d>& merged) {
  struct CellHash {
    size_t operator()(const std::array<int64_t, 3>& c) const {
      return static_cast<size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, std::vector<int>, CellHash> cells;
  cells.reserve(vertices.size());
  std::vector<int> remap(vertices.size());
  const double cell = tolerance > 0 ? tolerance : 1.0;
  const double tolerance2 = tolerance * tolerance;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d& v = vertices[i];
    const std::array<int64_t, 3> key{static_cast<int64_t>(std::floor(v.x() / cell)),
                                     static_cast<int64_t>(std::floor(v.y() / cell)),
                                     static_cast<int64_t>(std::floor(v.z() / cell))};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == cells.end()) continue;
          for (int candidate : it->second)
            if ((merged[candidate] - v).squaredNorm() <= tolerance2) {
              found = candidate;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(merged.size());
      merged.push_back(v);
      cells[key].push_back(found);
    }
    remap[i] = found;
  }
  return remap;
}

struct EdgeUse {
  uint64_t key;  // (min vertex << 32) | max vertex
  int face;
  bool forward;  // the face runs min -> max
};

void requireUsableInput(const TriangleMesh& input, const std::string& name) {
  if (input.triangles.empty() || input.vertices.empty())
    throw Error(ErrorKind::Geometry, name, "", "mesh has no triangles");
  for (const auto& v : input.vertices)
    if (!v.allFinite()) throw Error(ErrorKind::Geometry, name, "", "mesh has a NaN or infinite vertex coordinate");
  const int vertex_count = static_cast<int>(input.vertices.size());
  for (const auto& t : input.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= vertex_count)
        throw Error(ErrorKind::Geometry, name, "", "triangle index " + std::to_string(t[k]) + " out of range");
}

// The faces on the merged vertices: those that collapsed to an edge or a point are dropped,
// and so are repeats of the same three vertices. Zero-area faces with three distinct
// vertices stay: they close T-junctions. A repeat with the opposite orientation is the wall
// between two solids that touch face to face (two boxes of one link): both copies go, which
// leaves the closed surface of the union.
std::vector<Eigen::Vector3i> distinctFaces(const std::vector<Eigen::Vector3i>& triangles, const std::vector<int>& remap,
                                           RepairReport& report) {
  struct Kept {
    std::array<int, 3> sorted;
    bool even;  // orientation: the face is an even permutation of its sorted vertices
    int face;   // index into faces
  };
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(triangles.size());
  std::vector<bool> dropped;
  std::unordered_map<uint64_t, std::vector<Kept>> seen;  // hash of the sorted triple
  for (const auto& t : triangles) {
    const Eigen::Vector3i f(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++report.removed_degenerate;
      continue;
    }
    std::array<int, 3> sorted{f[0], f[1], f[2]};
    std::sort(sorted.begin(), sorted.end());
    // Rotations of the sorted triple are the even permutations.
    const bool even = (f[0] == sorted[0] && f[1] == sorted[1]) || (f[0] == sorted[1] && f[1] == sorted[2]) ||
                      (f[0] == sorted[2] && f[1] == sorted[0]);
    const uint64_t h = (static_cast<uint64_t>(sorted[0]) * 0x9E3779B97F4A7C15ULL) ^
                       (static_cast<uint64_t>(sorted[1]) * 0xC2B2AE3D27D4EB4FULL) ^
                       (static_cast<uint64_t>(sorted[2]) * 0x165667B19E3779F9ULL);
    auto& bucket = seen[h];
    auto match = std::find_if(bucket.begin(), bucket.end(), [&](const Kept& k) { return k.sorted == sorted; });
    if (match != bucket.end()) {
      ++report.removed_duplicate_faces;
      if (match->even != even && !dropped[match->face]) {
        dropped[match->face] = true;  // the pair cancels
        ++report.removed_duplicate_faces;
      }
      continue;
    }
    bucket.push_back({sorted, even, static_cast<int>(faces.size())});
    faces.push_back(f);
    dropped.push_back(false);
  }
  size_t kept = 0;
  for (size_t i = 0; i < faces.size(); ++i)
    if (!dropped[i]) faces[kept++] = faces[i];
  faces.resize(kept);
  return faces;
}

// Keeps the merged vertices that some face uses (merged duplicates and vertices only used by
// dropped faces disappear) and renumbers the faces.
void compactVertices(const std::vector<Eigen::Vector3d>& merged, std::vector<Eigen::Vector3i>& faces,
                     std::vector<Eigen::Vector3d>& vertices) {
  std::vector<int> used(merged.size(), 0);
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) used[f[k]] = 1;
  std::vector<int> compact(merged.size(), -1);
  for (size_t i = 0; i < merged.size(); ++i)
    if (used[i]) {
      compact[i] = static_cast<int>(vertices.size());
      vertices.push_back(merged[i]);
    }
  for (auto& f : faces)
    for (int k = 0; k < 3; ++k) f[k] = compact[f[k]];
}

// Per face, its neighbours across manifold edges (exactly two faces); faces touching a
// boundary or non-manifold edge mark their shell as open.
struct EdgeAdjacency {
  std::vector<std::array<int, 3>> neighbour;
  std::vector<std::array<bool, 3>> same_direction;  // the neighbour runs the shared edge the same way
  std::vector<int> neighbour_count;
  std::vector<bool> touches_bad_edge;
  std::vector<std::vector<int>> extra_links;  // non-manifold fans, for shell connectivity only
  int boundary_edges = 0, nonmanifold_edges = 0;
};

EdgeAdjacency edgeAdjacency(const std::vector<Eigen::Vector3i>& faces) {
  std::vector<EdgeUse> edges;
  edges.reserve(faces.size() * 3);
  for (int fi = 0; fi < static_cast<int>(faces.size()); ++fi)
    for (int k = 0; k < 3; ++k) {
      const int a = faces[fi][k], b = faces[fi][(k + 1) % 3];
      const uint64_t lo = std::min(a, b), hi = std::max(a, b);
      edges.push_back({(lo << 32) | hi, fi, a < b});
    }
  std::sort(edges.begin(), edges.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key != y.key ? x.key < y.key : x.face < y.face;
  });
  const int face_count = static_cast<int>(faces.size());
  EdgeAdjacency adjacency;
  adjacency.neighbour.assign(face_count, {-1, -1, -1});
  adjacency.same_direction.resize(face_count);
  adjacency.neighbour_count.assign(face_count, 0);
  adjacency.touches_bad_edge.assign(face_count, false);
  auto& neighbour = adjacency.neighbour;
  auto& same_direction = adjacency.same_direction;
  auto& neighbour_count = adjacency.neighbour_count;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const size_t uses = j - i;
    if (uses == 2) {
      const EdgeUse& e0 = edges[i];
      const EdgeUse& e1 = edges[i + 1];
      const bool same = e0.forward == e1.forward;
      neighbour[e0.face][neighbour_count[e0.face]] = e1.face;
      same_direction[e0.face][neighbour_count[e0.face]++] = same;
      neighbour[e1.face][neighbour_count[e1.face]] = e0.face;
      same_direction[e1.face][neighbour_count[e1.face]++] = same;
    } else {
      if (uses == 1) ++adjacency.boundary_edges; else ++adjacency.nonmanifold_edges;
      std::vector<int> fan;
      for (size_t k = i; k < j; ++k) {
        adjacency.touches_bad_edge[edges[k].face] = true;
        fan.push_back(edges[k].face);
      }
      if (fan.size() > 1) adjacency.extra_links.push_back(std::move(fan));
    }
    i = j;
  }
  return adjacency;
}

// Shells (faces connected through any shared edge) into `shell_of_triangle`, and each face's
// orientation propagated across manifold edges (a neighbour must run the shared edge the other
// way round): `flip` per face, and per shell whether that propagation met a contradiction.
struct ShellOrientation {
  std::vector<bool> flip;
  std::vector<bool> shell_conflict;
};

ShellOrientation orientShells(const EdgeAdjacency& adjacency, std::vector<int>& shell_of_triangle) {
  const int face_count = static_cast<int>(adjacency.neighbour.size());
  const auto& extra_links = adjacency.extra_links;
  std::vector<std::vector<int>> fan_links(face_count);
  for (int li = 0; li < static_cast<int>(extra_links.size()); ++li)
    for (int f : extra_links[li]) fan_links[f].push_back(li);
  shell_of_triangle.assign(face_count, -1);
  ShellOrientation result;
  std::vector<bool>& flip = result.flip;
  flip.assign(face_count, false);
  std::vector<bool> oriented(face_count, false);
  for (int seed = 0; seed < face_count; ++seed) {
    if (shell_of_triangle[seed] >= 0) continue;
    const int shell = static_cast<int>(result.shell_conflict.size());
    result.shell_conflict.push_back(false);
    // Orientation BFS first (manifold edges only), then connectivity over bad edges may pull
    // in faces that start their own orientation BFS inside the same shell.
    std::deque<int> shell_queue{seed};
    shell_of_triangle[seed] = shell;
    while (!shell_queue.empty()) {
      const int start = shell_queue.front();
      shell_queue.pop_front();
      if (!oriented[start]) {
        oriented[start] = true;
        std::deque<int> queue{start};
        while (!queue.empty()) {
          const int f = queue.front();
          queue.pop_front();
          for (int k = 0; k < adjacency.neighbour_count[f]; ++k) {
            const int g = adjacency.neighbour[f][k];
            const bool g_flip = flip[f] ^ adjacency.same_direction[f][k];
            if (oriented[g]) {
              if (flip[g] != g_flip) result.shell_conflict[shell] = true;
              continue;
            }
            oriented[g] = true;
            flip[g] = g_flip;
            shell_of_triangle[g] = shell;
            queue.push_back(g);
            shell_queue.push_back(g);
          }
        }
      }
      for (int li : fan_links[start])
        for (int g : extra_links[li])
          if (shell_of_triangle[g] < 0) {
            shell_of_triangle[g] = shell;
            shell_queue.push_back(g);
          }
    }
  }
  return result;
}

// Applies the propagated orientation, reversing closed shells of negative signed volume
// (inside out); returns the number of faces flipped. Volumes against a vertex of the mesh
// rather than the origin, to limit cancellation far from the origin.
int orientOutward(const RepairedMesh& out, const std::vector<bool>& flip, std::vector<Eigen::Vector3i>& faces) {
  const int face_count = static_cast<int>(faces.size());
  const Eigen::Vector3d reference = out.mesh.vertices.front();
  std::vector<double> shell_six_volume(out.shell_closed.size(), 0.0);
  for (int f = 0; f < face_count; ++f) {
    const int b = flip[f] ? 2 : 1, c = flip[f] ? 1 : 2;
    const Eigen::Vector3d pa = out.mesh.vertices[faces[f][0]] - reference;
    const Eigen::Vector3d pb = out.mesh.vertices[faces[f][b]] - reference;
    const Eigen::Vector3d pc = out.mesh.vertices[faces[f][c]] - reference;
    shell_six_volume[out.shell_of_triangle[f]] += pa.dot(pb.cross(pc));
  }
  int flipped_faces = 0;
  for (int f = 0; f < face_count; ++f) {
    const int s = out.shell_of_triangle[f];
    const bool reverse_shell = out.shell_closed[s] && shell_six_volume[s] < 0;
    if (flip[f] != reverse_shell) {
      std::swap(faces[f][1], faces[f][2]);
      ++flipped_faces;
    }
  }
  return flipped_faces;
}

std::string repairNote(const RepairReport& report, int flipped_faces, const EdgeAdjacency& adjacency, int conflicts) {
  std::string note;
  auto add = [&note](const std::string& part) { note += (note.empty() ? "" : "; ") + part; };
  if (report.merged_vertices) add("merged " + std::to_string(report.merged_vertices) + " duplicate vertices");
  if (report.removed_degenerate) add("removed " + std::to_string(report.removed_degenerate) + " degenerate triangles");
  if (report.removed_duplicate_faces)
    add("removed " + std::to_string(report.removed_duplicate_faces) + " duplicate triangles");
  if (flipped_faces) add("flipped " + std::to_string(flipped_faces) + " triangles to orient outward");
  if (adjacency.boundary_edges) add(std::to_string(adjacency.boundary_edges) + " boundary edges");
  if (adjacency.nonmanifold_edges) add(std::to_string(adjacency.nonmanifold_edges) + " non-manifold edges");
  if (conflicts) add(std::to_string(conflicts) + " non-orientable shells");
  if (report.shells > 1) add(std::to_string(report.shells) + " shells");
  return note;
}

}  // namespace

RepairedMesh repairMesh(const TriangleMesh& input, double merge_tolerance, const std::string& name) {
  requireUsableInput(input, name);
  RepairedMesh out;
  RepairReport& report = out.report;

  // 1. Shared vertices.
  std::vector<Eigen::Vector3d> merged;
  merged.reserve(input.vertices.size());
  const std::vector<int> remap = mergeVertices(input.vertices, merge_tolerance, merged);

  // 2. Faces, without collapsed faces and repeats, on the vertices they use.
  std::vector<Eigen::Vector3i> faces = distinctFaces(input.triangles, remap, report);
  compactVertices(merged, faces, out.mesh.vertices);
  report.merged_vertices = static_cast<int>(input.vertices.size() - merged.size());
  if (faces.empty()) throw Error(ErrorKind::Geometry, name, "", "mesh has only degenerate triangles");

  // 3. Edge adjacency.
  const EdgeAdjacency adjacency = edgeAdjacency(faces);

  // 4. Shells and their orientation; a shell is closed when no face of it touches a boundary
  // or non-manifold edge and its orientation is consistent.
  const ShellOrientation orientation = orientShells(adjacency, out.shell_of_triangle);
  const int shell_count = static_cast<int>(orientation.shell_conflict.size());
  out.shell_closed.assign(shell_count, true);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    if (adjacency.touches_bad_edge[f] || orientation.shell_conflict[out.shell_of_triangle[f]])
      out.shell_closed[out.shell_of_triangle[f]] = false;

  // 5. Outward.
  const int flipped_faces = orientOutward(out, orientation.flip, faces);
  report.reoriented = flipped_faces > 0;
  report.shells = shell_count;
  report.closed = std::all_of(out.shell_closed.begin(), out.shell_closed.end(), [](bool c) { return c; });
  out.mesh.triangles = std::move(faces);
  const int conflicts =
      static_cast<int>(std::count(orientation.shell_conflict.begin(), orientation.shell_conflict.end(), true));
  report.note = repairNote(report, flipped_faces, adjacency, conflicts);
  return out;
}

}  // namespace sg::geometry
