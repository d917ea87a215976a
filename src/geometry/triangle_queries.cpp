#include "sphereguard/geometry/triangle_queries.h"

#include <algorithm>
#include <limits>

namespace sg::geometry {

namespace {

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0) return a;
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

double boxSquaredDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = (box.min() - p).cwiseMax(p - box.max()).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace

// Voronoi-region walk over the triangle (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double denom = d1 - d3;
    return denom > 0 ? Eigen::Vector3d(a + (d1 / denom) * ab) : closestPointOnSegment(p, a, b);
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double denom = d2 - d6;
    return denom > 0 ? Eigen::Vector3d(a + (d2 / denom) * ac) : closestPointOnSegment(p, a, c);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double denom = (d4 - d3) + (d5 - d6);
    return denom > 0 ? Eigen::Vector3d(b + ((d4 - d3) / denom) * (c - b)) : closestPointOnSegment(p, b, c);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Zero-area triangle: the answer is on one of its edges.
    const Eigen::Vector3d candidates[3] = {closestPointOnSegment(p, a, b), closestPointOnSegment(p, b, c),
                                           closestPointOnSegment(p, c, a)};
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if ((candidates[k] - p).squaredNorm() < (candidates[best] - p).squaredNorm()) best = k;
    return candidates[best];
  }
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

// Separating axis test (Akenine-Möller): box face normals, triangle normal, 9 edge cross axes.
bool triangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d center = box.center();
  const Eigen::Vector3d half = 0.5 * box.sizes();
  const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = std::min({v0[axis], v1[axis], v2[axis]});
    const double hi = std::max({v0[axis], v1[axis], v2[axis]});
    if (lo > half[axis] || hi < -half[axis]) return false;
  }
  const Eigen::Vector3d edges[3] = {v1 - v0, v2 - v1, v0 - v2};
  for (const auto& e : edges)
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d l = Eigen::Vector3d::Unit(axis).cross(e);
      const double p0 = l.dot(v0), p1 = l.dot(v1), p2 = l.dot(v2);
      const double r = half.dot(l.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  const Eigen::Vector3d n = edges[0].cross(edges[1]);
  const double r = half.dot(n.cwiseAbs());
  const double s = n.dot(v0);
  return std::abs(s) <= r;
}

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) {
  const int count = static_cast<int>(mesh.triangles.size());
  if (count == 0) return;
  order_.resize(count);
  std::vector<Eigen::Vector3d> centroids(count);
  for (int i = 0; i < count; ++i) {
    order_[i] = i;
    const auto& t = mesh.triangles[i];
    centroids[i] = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
  }
  nodes_.reserve(2 * count);
  corners_.resize(count);
  // corners_ is filled after the build, in the order the build leaves order_ in.
  nodes_.emplace_back();
  std::vector<std::pair<int, std::pair<int, int>>> pending{{0, {0, count}}};
  while (!pending.empty()) {
    const auto [node, range] = pending.back();
    pending.pop_back();
    const auto [begin, end] = range;
    Eigen::AlignedBox3d box, centroid_box;
    for (int i = begin; i < end; ++i) {
      const auto& t = mesh.triangles[order_[i]];
      for (int k = 0; k < 3; ++k) box.extend(mesh.vertices[t[k]]);
      centroid_box.extend(centroids[order_[i]]);
    }
    nodes_[node].box = box;
    constexpr int kLeafSize = 4;
    int axis;
    centroid_box.sizes().maxCoeff(&axis);
    if (end - begin <= kLeafSize || centroid_box.sizes()[axis] <= 0) {
      nodes_[node].first = begin;
      nodes_[node].count = end - begin;
      continue;
    }
    const int middle = (begin + end) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                     [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
    const int left = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[node].first = left;
    nodes_[node].count = 0;
    pending.push_back({left, {begin, middle}});
    pending.push_back({left + 1, {middle, end}});
  }
  for (int i = 0; i < count; ++i) {
    const auto& t = mesh.triangles[order_[i]];
    corners_[i].col(0) = mesh.vertices[t[0]];
    corners_[i].col(1) = mesh.vertices[t[1]];
    corners_[i].col(2) = mesh.vertices[t[2]];
  }
}

TriangleBvh::Nearest TriangleBvh::nearest(const Eigen::Vector3d& p) const {
  Nearest best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  // Depth-first, nearer child first, pruning boxes farther than the best point so far.
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxSquaredDistance(node.box, p) >= best.squared_distance) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Eigen::Vector3d q = closestPointOnTriangle(p, corners_[i].col(0), corners_[i].col(1), corners_[i].col(2));
        const double d2 = (q - p).squaredNorm();
        if (d2 < best.squared_distance) {
          best.squared_distance = d2;
          best.point = q;
          best.triangle = order_[i];
        }
      }
      continue;
    }
    const int left = node.first, right = node.first + 1;
    const double dl = boxSquaredDistance(nodes_[left].box, p), dr = boxSquaredDistance(nodes_[right].box, p);
    // Push the farther child first so that the nearer one is searched first.
    if (dl <= dr) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  return best;
}

}  // namespace sg::geometry
