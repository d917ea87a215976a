#include "geometry/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "common/error.h"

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

}  // namespace

RepairedMesh repairMesh(const TriangleMesh& input, double merge_tolerance, const std::string& name) {
  if (input.triangles.empty() || input.vertices.empty())
    throw Error(ErrorKind::Geometry, name, "", "mesh has no triangles");
  for (const auto& v : input.vertices)
    if (!v.allFinite()) throw Error(ErrorKind::Geometry, name, "", "mesh has a NaN or infinite vertex coordinate");
  const int vertex_count = static_cast<int>(input.vertices.size());
  for (const auto& t : input.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= vertex_count)
        throw Error(ErrorKind::Geometry, name, "", "triangle index " + std::to_string(t[k]) + " out of range");

  RepairedMesh out;
  RepairReport& report = out.report;

  // 1. Shared vertices.
  std::vector<Eigen::Vector3d> merged;
  merged.reserve(input.vertices.size());
  const std::vector<int> remap = mergeVertices(input.vertices, merge_tolerance, merged);

  // 2. Faces: drop those that collapsed to an edge or a point, and repeats of the same three
  // vertices. Zero-area faces with three distinct vertices stay: they close T-junctions.
  // A repeat with the opposite orientation is the wall between two solids that touch face to
  // face (two boxes of one link): both copies go, which leaves the closed surface of the union.
  struct Kept {
    std::array<int, 3> sorted;
    bool even;  // orientation: the face is an even permutation of its sorted vertices
    int face;   // index into faces
  };
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(input.triangles.size());
  std::vector<bool> dropped;
  std::unordered_map<uint64_t, std::vector<Kept>> seen;  // hash of the sorted triple
  for (const auto& t : input.triangles) {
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
  {
    size_t kept = 0;
    for (size_t i = 0; i < faces.size(); ++i)
      if (!dropped[i]) faces[kept++] = faces[i];
    faces.resize(kept);
  }
  std::vector<int> used(merged.size(), 0);
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k) used[f[k]] = 1;

  // Compact the vertices: merged duplicates and vertices only used by dropped faces disappear.
  std::vector<int> compact(merged.size(), -1);
  for (size_t i = 0; i < merged.size(); ++i)
    if (used[i]) {
      compact[i] = static_cast<int>(out.mesh.vertices.size());
      out.mesh.vertices.push_back(merged[i]);
    }
  report.merged_vertices = static_cast<int>(input.vertices.size() - merged.size());
  for (auto& f : faces)
    for (int k = 0; k < 3; ++k) f[k] = compact[f[k]];
  if (faces.empty()) throw Error(ErrorKind::Geometry, name, "", "mesh has only degenerate triangles");

  // 3. Edge adjacency.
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

  // Per face, its neighbours across manifold edges (exactly two faces); faces touching a
  // boundary or non-manifold edge mark their shell as open.
  const int face_count = static_cast<int>(faces.size());
  std::vector<std::array<int, 3>> neighbour(face_count, {-1, -1, -1});
  std::vector<std::array<bool, 3>> same_direction(face_count);
  std::vector<int> neighbour_count(face_count, 0);
  std::vector<bool> touches_bad_edge(face_count, false);
  std::vector<std::vector<int>> extra_links;  // non-manifold fans, for shell connectivity only
  int boundary_edges = 0, nonmanifold_edges = 0;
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
      if (uses == 1) ++boundary_edges; else ++nonmanifold_edges;
      std::vector<int> fan;
      for (size_t k = i; k < j; ++k) {
        touches_bad_edge[edges[k].face] = true;
        fan.push_back(edges[k].face);
      }
      if (fan.size() > 1) extra_links.push_back(std::move(fan));
    }
    i = j;
  }

  // 4. Shells (connected through any shared edge) and orientation propagated across manifold
  // edges: a neighbour must run the shared edge the other way round.
  std::vector<std::vector<int>> fan_links(face_count);
  for (int li = 0; li < static_cast<int>(extra_links.size()); ++li)
    for (int f : extra_links[li]) fan_links[f].push_back(li);
  out.shell_of_triangle.assign(face_count, -1);
  std::vector<bool> flip(face_count, false);
  std::vector<bool> oriented(face_count, false);
  std::vector<bool> shell_conflict;
  int flipped_faces = 0;
  for (int seed = 0; seed < face_count; ++seed) {
    if (out.shell_of_triangle[seed] >= 0) continue;
    const int shell = static_cast<int>(shell_conflict.size());
    shell_conflict.push_back(false);
    // Orientation BFS first (manifold edges only), then connectivity over bad edges may pull
    // in faces that start their own orientation BFS inside the same shell.
    std::deque<int> shell_queue{seed};
    out.shell_of_triangle[seed] = shell;
    while (!shell_queue.empty()) {
      const int start = shell_queue.front();
      shell_queue.pop_front();
      if (!oriented[start]) {
        oriented[start] = true;
        std::deque<int> queue{start};
        while (!queue.empty()) {
          const int f = queue.front();
          queue.pop_front();
          for (int k = 0; k < neighbour_count[f]; ++k) {
            const int g = neighbour[f][k];
            const bool g_flip = flip[f] ^ same_direction[f][k];
            if (oriented[g]) {
              if (flip[g] != g_flip) shell_conflict[shell] = true;
              continue;
            }
            oriented[g] = true;
            flip[g] = g_flip;
            out.shell_of_triangle[g] = shell;
            queue.push_back(g);
            shell_queue.push_back(g);
          }
        }
      }
      for (int li : fan_links[start])
        for (int g : extra_links[li])
          if (out.shell_of_triangle[g] < 0) {
            out.shell_of_triangle[g] = shell;
            shell_queue.push_back(g);
          }
    }
  }
  const int shell_count = static_cast<int>(shell_conflict.size());
  out.shell_closed.assign(shell_count, true);
  for (int f = 0; f < face_count; ++f)
    if (touches_bad_edge[f] || shell_conflict[out.shell_of_triangle[f]]) out.shell_closed[out.shell_of_triangle[f]] = false;

  // 5. Outward: a closed shell with negative signed volume is inside out. Volumes against a
  // vertex of the mesh rather than the origin, to limit cancellation far from the origin.
  const Eigen::Vector3d reference = out.mesh.vertices.front();
  std::vector<double> shell_six_volume(shell_count, 0.0);
  for (int f = 0; f < face_count; ++f) {
    const int b = flip[f] ? 2 : 1, c = flip[f] ? 1 : 2;
    const Eigen::Vector3d pa = out.mesh.vertices[faces[f][0]] - reference;
    const Eigen::Vector3d pb = out.mesh.vertices[faces[f][b]] - reference;
    const Eigen::Vector3d pc = out.mesh.vertices[faces[f][c]] - reference;
    shell_six_volume[out.shell_of_triangle[f]] += pa.dot(pb.cross(pc));
  }
  for (int f = 0; f < face_count; ++f) {
    const int s = out.shell_of_triangle[f];
    const bool reverse_shell = out.shell_closed[s] && shell_six_volume[s] < 0;
    if (flip[f] != reverse_shell) {
      std::swap(faces[f][1], faces[f][2]);
      ++flipped_faces;
    }
  }
  report.reoriented = flipped_faces > 0;
  report.shells = shell_count;
  report.closed = std::all_of(out.shell_closed.begin(), out.shell_closed.end(), [](bool c) { return c; });
  out.mesh.triangles = std::move(faces);

  std::string note;
  auto add = [&note](const std::string& part) { note += (note.empty() ? "" : "; ") + part; };
  if (report.merged_vertices) add("merged " + std::to_string(report.merged_vertices) + " duplicate vertices");
  if (report.removed_degenerate) add("removed " + std::to_string(report.removed_degenerate) + " degenerate triangles");
  if (report.removed_duplicate_faces)
    add("removed " + std::to_string(report.removed_duplicate_faces) + " duplicate triangles");
  if (flipped_faces) add("flipped " + std::to_string(flipped_faces) + " triangles to orient outward");
  if (boundary_edges) add(std::to_string(boundary_edges) + " boundary edges");
  if (nonmanifold_edges) add(std::to_string(nonmanifold_edges) + " non-manifold edges");
  const int conflicts = static_cast<int>(std::count(shell_conflict.begin(), shell_conflict.end(), true));
  if (conflicts) add(std::to_string(conflicts) + " non-orientable shells");
  if (shell_count > 1) add(std::to_string(shell_count) + " shells");
  report.note = note;
  return out;
}

}  // namespace sg::geometry
