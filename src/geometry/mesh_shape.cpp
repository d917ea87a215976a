#include "sphereguard/geometry/mesh_shape.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/internal/Side_of_triangle_mesh/Point_inside_vertical_ray_cast.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/geometry/hole_filling.h"
#include "sphereguard/geometry/mesh_repair.h"
#include "sphereguard/geometry/triangle_queries.h"

namespace sg::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
// The ray-parity test behind CGAL::Side_of_triangle_mesh, called on our own prebuilt tree of
// a triangle soup: Side_of_triangle_mesh itself insists on a halfedge mesh (which pinched
// vertices of real meshes break) and would build its tree lazily. Stateless, so thread-safe.
using RayParity = CGAL::internal::Point_inside_vertical_ray_cast<Kernel, Tree>;

Point toPoint(const Eigen::Vector3d& v) { return Point(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// A uniform double in [0, 1) from 53 random bits: unlike std::uniform_real_distribution the
// sequence is the same with every standard library, so a seed means the same samples everywhere.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::vector<Triangle> toTriangles(const TriangleMesh& mesh) {
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Triangle tri(toPoint(mesh.vertices[t[0]]), toPoint(mesh.vertices[t[1]]), toPoint(mesh.vertices[t[2]]));
    // A zero-area face covers no area, so leaving it out of the ray-parity count changes no
    // answer, while keeping it would make rays grazing it retry forever in degenerate cases.
    if (CGAL::collinear(tri[0], tri[1], tri[2])) continue;
    triangles.push_back(tri);
  }
  return triangles;
}

// A triangle set with its AABB tree, built eagerly so that const queries never build.
struct TriangleSet {
  std::vector<Triangle> triangles;
  Tree tree;
  explicit TriangleSet(std::vector<Triangle> tris) : triangles(std::move(tris)) {
    tree.insert(triangles.begin(), triangles.end());
    tree.build();
  }
};

// One closed shell used for ray-parity inside tests.
struct InsideShell {
  TriangleSet set;
  Eigen::AlignedBox3d box;
  explicit InsideShell(std::vector<Triangle> tris) : set(std::move(tris)) {
    box.setEmpty();
    for (const auto& t : set.triangles)
      for (int k = 0; k < 3; ++k) box.extend(toEigen(t[k]));
  }
};

enum CellState : uint8_t { kOutside = 0, kInside = 1, kBoundary = 2 };

}  // namespace

struct MeshShape::Impl {
  std::string name;
  RepairReport report;
  TriangleMesh surface;
  TriangleMesh solid;
  double volume = 0;
  double area = 0;
  Eigen::AlignedBox3d bounds;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> principal;
  std::vector<double> area_cdf;  // cumulative triangle areas of surface, for sampling
  std::vector<Eigen::Vector3d> face_normals;

  TriangleBvh surface_bvh;  // distances to surface()
  TriangleBvh hull_bvh;     // distances to solid() when it is the hull
  std::vector<std::unique_ptr<InsideShell>> inside_shells;  // solid = union of these

  // Occupancy grid over the bounds: cells that no triangle touches are wholly inside or
  // outside, so most queries never reach the ray cast.
  Eigen::Vector3d grid_origin;
  double cell = 1;
  Eigen::Vector3i dims{0, 0, 0};
  std::vector<uint8_t> cells;

  bool exactInside(const Eigen::Vector3d& p) const {
    const Point q = toPoint(p);
    for (const auto& shell : inside_shells) {
      if (!shell->box.contains(p)) continue;
      if (RayParity()(q, shell->set.tree) != CGAL::ON_UNBOUNDED_SIDE) return true;
    }
    return false;
  }

  // 0/1/2 per CellState, or kOutside beyond the grid.
  uint8_t cellState(const Eigen::Vector3d& p, size_t* index_out = nullptr) const {
    const Eigen::Vector3d r = (p - grid_origin) / cell;
    if (!(r.x() >= 0 && r.y() >= 0 && r.z() >= 0 && r.x() < dims.x() && r.y() < dims.y() && r.z() < dims.z()))
      return kOutside;
    const size_t index = (static_cast<size_t>(r.z()) * dims.y() + static_cast<size_t>(r.y())) * dims.x() +
                         static_cast<size_t>(r.x());
    if (index_out) *index_out = index;
    return cells[index];
  }

  bool inside(const Eigen::Vector3d& p) const {
    const uint8_t state = cellState(p);
    if (state == kBoundary) return exactInside(p);
    return state == kInside;
  }

  void buildGrid();
  std::vector<Eigen::Vector3d> rejectionSample(const Eigen::AlignedBox3d& box, size_t count, uint64_t seed,
                                               bool want_inside) const;
  double gridVolume() const;
};

void MeshShape::Impl::buildGrid() {
  // Cubic cells, about kTargetCells of them over the bounds (at most kMaxPerAxis along any
  // axis): a few milliseconds to build, and fine enough that most uniform queries in the
  // bounds land in cells the surface does not touch.
  constexpr double kTargetCells = 262144;  // 64^3
  constexpr int kMaxPerAxis = 256;
  const Eigen::Vector3d extent = bounds.sizes().cwiseMax(1e-12 * bounds.sizes().maxCoeff());
  cell = std::max(std::cbrt(extent.prod() / kTargetCells), extent.maxCoeff() / kMaxPerAxis);
  // One spare cell on every side so that the solid is strictly inside the grid.
  dims = Eigen::Vector3i((extent.array() / cell).ceil().cast<int>() + 2);
  grid_origin = bounds.min() - Eigen::Vector3d::Constant(cell);
  const size_t total = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  cells.assign(total, kOutside);
  auto indexOf = [&](int i, int j, int k) { return (static_cast<size_t>(k) * dims.y() + j) * dims.x() + i; };

  // Mark every cell a triangle of the solid touches (closed boxes, slightly grown, so that
  // rounding in the cell index of a query can never land on an unmarked neighbour).
  std::vector<uint8_t> touched(total, 0);
  const double grow = 1e-6 * cell;
  for (const auto& t : solid.triangles) {
    const Eigen::Vector3d& a = solid.vertices[t[0]];
    const Eigen::Vector3d& b = solid.vertices[t[1]];
    const Eigen::Vector3d& c = solid.vertices[t[2]];
    const Eigen::Vector3d tmin = a.cwiseMin(b).cwiseMin(c), tmax = a.cwiseMax(b).cwiseMax(c);
    Eigen::Vector3i lo, hi;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::clamp(static_cast<int>(std::floor((tmin[axis] - grow - grid_origin[axis]) / cell)), 0, dims[axis] - 1);
      hi[axis] = std::clamp(static_cast<int>(std::floor((tmax[axis] + grow - grid_origin[axis]) / cell)), 0, dims[axis] - 1);
    }
    const bool single = lo == hi;
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const size_t idx = indexOf(i, j, k);
          if (touched[idx]) continue;
          if (!single) {
            const Eigen::Vector3d cmin = grid_origin + cell * Eigen::Vector3d(i, j, k);
            const Eigen::AlignedBox3d box(cmin - Eigen::Vector3d::Constant(grow),
                                          cmin + Eigen::Vector3d::Constant(cell + grow));
            if (!triangleIntersectsBox(a, b, c, box)) continue;
          }
          touched[idx] = 1;
        }
  }

  // Untouched cells connected through faces share one side of the surface: classify one cell
  // per connected component exactly, then fill.
  std::vector<uint8_t> visited(total, 0);
  std::vector<size_t> stack, component;
  for (size_t start = 0; start < total; ++start) {
    if (touched[start]) {
      cells[start] = kBoundary;
      continue;
    }
    if (visited[start]) continue;
    component.clear();
    stack.assign(1, start);
    visited[start] = 1;
    while (!stack.empty()) {
      const size_t idx = stack.back();
      stack.pop_back();
      component.push_back(idx);
      const int i = static_cast<int>(idx % dims.x());
      const int j = static_cast<int>((idx / dims.x()) % dims.y());
      const int k = static_cast<int>(idx / (static_cast<size_t>(dims.x()) * dims.y()));
      const int ni[6] = {i - 1, i + 1, i, i, i, i}, nj[6] = {j, j, j - 1, j + 1, j, j}, nk[6] = {k, k, k, k, k - 1, k + 1};
      for (int n = 0; n < 6; ++n) {
        if (ni[n] < 0 || nj[n] < 0 || nk[n] < 0 || ni[n] >= dims.x() || nj[n] >= dims.y() || nk[n] >= dims.z()) continue;
        const size_t nidx = indexOf(ni[n], nj[n], nk[n]);
        if (touched[nidx] || visited[nidx]) continue;
        visited[nidx] = 1;
        stack.push_back(nidx);
      }
    }
    const int i = static_cast<int>(start % dims.x());
    const int j = static_cast<int>((start / dims.x()) % dims.y());
    const int k = static_cast<int>(start / (static_cast<size_t>(dims.x()) * dims.y()));
    const Eigen::Vector3d center = grid_origin + cell * (Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Constant(0.5));
    const uint8_t state = exactInside(center) ? kInside : kOutside;
    for (size_t idx : component) cells[idx] = state;
  }
}

double MeshShape::Impl::gridVolume() const {
  // Inside cells count whole; boundary cells by a 2x2x2 jittered stratified point set each
  // (errors of independent cells average out: ~1e-4 of the volume on a 64^3 grid).
  // The jitter matters: with fixed offsets, every cell a flat face crosses at the same height
  // errs the same way and the errors add up instead of cancelling.
  std::mt19937_64 rng(0x5eed);
  double inside_cells = 0;
  constexpr int kPerAxis = 2;
  for (size_t idx = 0; idx < cells.size(); ++idx) {
    if (cells[idx] == kInside) {
      inside_cells += 1;
    } else if (cells[idx] == kBoundary) {
      const int i = static_cast<int>(idx % dims.x());
      const int j = static_cast<int>((idx / dims.x()) % dims.y());
      const int k = static_cast<int>(idx / (static_cast<size_t>(dims.x()) * dims.y()));
      int hits = 0;
      for (int a = 0; a < kPerAxis; ++a)
        for (int b = 0; b < kPerAxis; ++b)
          for (int c = 0; c < kPerAxis; ++c) {
            const Eigen::Vector3d jitter(uniform01(rng), uniform01(rng), uniform01(rng));
            const Eigen::Vector3d offset = (Eigen::Vector3d(a, b, c) + jitter) / kPerAxis;
            if (exactInside(grid_origin + cell * (Eigen::Vector3d(i, j, k) + offset))) ++hits;
          }
      inside_cells += static_cast<double>(hits) / (kPerAxis * kPerAxis * kPerAxis);
    }
  }
  return inside_cells * cell * cell * cell;
}

namespace {

// Centroid and unit axis of largest second moment of the volume bounded by a closed,
// outward mesh, from exact tetrahedron integrals.
std::pair<Eigen::Vector3d, Eigen::Vector3d> volumePrincipalAxis(const TriangleMesh& mesh) {
  const Eigen::Vector3d reference = mesh.vertices.front();
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - reference;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - reference;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - reference;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d sum = a + b + c;  // the fourth vertex is the reference (zero)
    volume += v;
    first += v * sum / 4.0;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  const Eigen::Vector3d centroid_local = first / volume;
  const Eigen::Matrix3d covariance = second / volume - centroid_local * centroid_local.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d axis = solver.eigenvectors().col(2).normalized();
  // A fixed sign, so that the same mesh always yields the same axis.
  int largest;
  axis.cwiseAbs().maxCoeff(&largest);
  if (axis[largest] < 0) axis = -axis;
  return {centroid_local + reference, axis};
}

bool boxesOverlap(const std::vector<std::unique_ptr<InsideShell>>& shells) {
  for (size_t i = 0; i < shells.size(); ++i)
    for (size_t j = i + 1; j < shells.size(); ++j)
      if (shells[i]->box.intersects(shells[j]->box)) return true;
  return false;
}

}  // namespace

MeshShape::MeshShape(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MeshShape::MeshShape(MeshShape&&) noexcept = default;
MeshShape& MeshShape::operator=(MeshShape&&) noexcept = default;
MeshShape::~MeshShape() = default;

namespace {

// Below this share of its hull's volume a filled surface is taken for a skin (see closeByFilling).
// Open boxes, tubes and concave brackets fill to 50-100%; Baxter's visual covers to 5-15%.
constexpr double kMinFilledShareOfHull = 0.25;

// An open surface that a few patches make watertight is the link's own shape; its convex hull
// can be much larger (concave bodies, hands, brackets). Replaces `repaired` by the filled,
// re-repaired surface and returns "" when that is closed and not a skin; otherwise leaves it
// and returns why not.
std::string closeByFilling(RepairedMesh& repaired, double merge_tolerance, const std::string& name) {
  const HoleFilling filled = fillHoles(repaired.mesh);
  if (!filled.failure.empty()) return filled.failure;
  RepairedMesh closed;
  try {
    closed = repairMesh(filled.mesh, merge_tolerance, name);
  } catch (const Error&) {
    return "filling its holes did not make it watertight";  // the patches cancelled the surface: a flat sheet
  }
  if (!closed.report.closed) return "filling its holes did not make it watertight";
  // A skin modelled with both faces of its wall (covers of visual meshes) fills into that
  // thin wall: watertight, but not the body behind it. The hull stays the solid.
  const double hull_volume = meshSignedVolume(convexHull(closed.mesh.vertices));
  const double share_of_hull = hull_volume > 0 ? meshSignedVolume(closed.mesh) / hull_volume : 0;
  if (share_of_hull < kMinFilledShareOfHull) {
    char share[32];
    std::snprintf(share, sizeof share, "%.0f%%", 100 * share_of_hull);
    return std::string("filled, it is a thin wall (") + share + " of its convex hull's volume), a skin";
  }
  RepairReport report = repaired.report;
  report.closed = true;
  report.shells = closed.report.shells;
  report.reoriented = report.reoriented || closed.report.reoriented;
  report.filled_holes = filled.holes;
  report.filled_area = filled.patch_area;
  char area[64];
  std::snprintf(area, sizeof area, "%.1f", filled.patch_area * 1e4);
  report.note += std::string(report.note.empty() ? "" : "; ") + "closed by filling " + std::to_string(filled.holes) +
                 (filled.holes == 1 ? " hole (" : " holes (") + area + " cm²)";
  repaired = std::move(closed);
  repaired.report = report;
  return "";
}

}  // namespace

MeshShape MeshShape::build(const TriangleMesh& mesh, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  impl->name = name;
  if (mesh.vertices.empty() || mesh.triangles.empty())
    throw Error(ErrorKind::Geometry, name, "", "mesh has no triangles");
  const Eigen::AlignedBox3d input_box = meshBounds(mesh);
  if (!input_box.min().allFinite() || !input_box.max().allFinite())
    throw Error(ErrorKind::Geometry, name, "", "mesh has a NaN or infinite vertex coordinate");
  const double diagonal = input_box.diagonal().norm();
  if (!(diagonal > 0)) throw Error(ErrorKind::Geometry, name, "", "mesh has zero extent");

  RepairedMesh repaired = repairMesh(mesh, 1e-9 * diagonal, name);
  const std::string fill_failure = repaired.report.closed ? "" : closeByFilling(repaired, 1e-9 * diagonal, name);
  impl->report = repaired.report;
  impl->surface = std::move(repaired.mesh);
  impl->area = meshArea(impl->surface);
  const double zero_volume = 1e-10 * diagonal * diagonal * diagonal;

  if (impl->report.closed) {
    impl->solid = impl->surface;
    // Shells become one inside test each: the solid is their union, which a single
    // ray-parity count would get wrong where shells overlap.
    std::vector<std::vector<Triangle>> per_shell(impl->report.shells);
    for (size_t f = 0; f < impl->surface.triangles.size(); ++f) {
      const auto& t = impl->surface.triangles[f];
      Triangle tri(toPoint(impl->surface.vertices[t[0]]), toPoint(impl->surface.vertices[t[1]]),
                   toPoint(impl->surface.vertices[t[2]]));
      if (!CGAL::collinear(tri[0], tri[1], tri[2])) per_shell[repaired.shell_of_triangle[f]].push_back(tri);
    }
    for (auto& tris : per_shell)
      if (!tris.empty()) impl->inside_shells.push_back(std::make_unique<InsideShell>(std::move(tris)));
  } else {
    impl->report.used_convex_hull = true;
    impl->solid = convexHull(impl->surface.vertices);
    if (impl->solid.empty()) throw Error(ErrorKind::Geometry, name, "", "mesh is flat: its convex hull has no volume");
    impl->inside_shells.push_back(std::make_unique<InsideShell>(toTriangles(impl->solid)));
    impl->hull_bvh = TriangleBvh(impl->solid);
    impl->report.note = "surface is not closed (" + (impl->report.note.empty() ? "open" : impl->report.note) +
                        "), holes not filled: " + fill_failure + "; inside tests use its convex hull";
  }
  impl->bounds = meshBounds(impl->solid);
  impl->surface_bvh = TriangleBvh(impl->surface);

  const double polyhedral_volume = meshSignedVolume(impl->solid);
  if (!(polyhedral_volume > zero_volume)) throw Error(ErrorKind::Geometry, name, "", "mesh encloses no volume");
  impl->buildGrid();
  const bool overlapping = impl->inside_shells.size() > 1 && boxesOverlap(impl->inside_shells);
  if (overlapping) {
    // The sum of shell volumes counts overlaps twice; the union's volume has to be measured.
    impl->volume = impl->gridVolume();
    impl->report.note += std::string(impl->report.note.empty() ? "" : "; ") +
                         "shells may overlap: volume estimated on the occupancy grid";
  } else {
    impl->volume = polyhedral_volume;
  }
  if (!(impl->volume > zero_volume)) throw Error(ErrorKind::Geometry, name, "", "mesh encloses no volume");
  impl->principal = volumePrincipalAxis(impl->solid);

  impl->area_cdf.reserve(impl->surface.triangles.size());
  impl->face_normals.reserve(impl->surface.triangles.size());
  double running = 0;
  for (const auto& t : impl->surface.triangles) {
    const Eigen::Vector3d& a = impl->surface.vertices[t[0]];
    const Eigen::Vector3d n = (impl->surface.vertices[t[1]] - a).cross(impl->surface.vertices[t[2]] - a);
    running += 0.5 * n.norm();
    impl->area_cdf.push_back(running);
    const double length = n.norm();
    impl->face_normals.push_back(length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero());
  }
  return MeshShape(std::move(impl));
}

const std::string& MeshShape::name() const { return impl_->name; }
const RepairReport& MeshShape::repair() const { return impl_->report; }
bool MeshShape::closed() const { return impl_->report.closed; }
const char* MeshShape::solidKind() const {
  if (impl_->report.used_convex_hull) return "convex hull";
  return impl_->report.filled_holes > 0 ? "holes filled" : "closed";
}
const TriangleMesh& MeshShape::surface() const { return impl_->surface; }
const TriangleMesh& MeshShape::solid() const { return impl_->solid; }
double MeshShape::volume() const { return impl_->volume; }
double MeshShape::area() const { return impl_->area; }
Eigen::AlignedBox3d MeshShape::bounds() const { return impl_->bounds; }

bool MeshShape::inside(const Eigen::Vector3d& p) const { return impl_->inside(p); }

double MeshShape::distanceToSurface(const Eigen::Vector3d& p) const {
  return std::sqrt(impl_->surface_bvh.nearest(p).squared_distance);
}

Eigen::Vector3d MeshShape::closestPoint(const Eigen::Vector3d& p) const {
  return impl_->surface_bvh.nearest(p).point;
}

double MeshShape::signedDistance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const {
  const TriangleBvh& boundary = impl_->hull_bvh.empty() ? impl_->surface_bvh : impl_->hull_bvh;
  const TriangleBvh::Nearest nearest = boundary.nearest(p);
  const double distance = std::sqrt(nearest.squared_distance);
  const double sign = impl_->inside(p) ? -1.0 : 1.0;
  gradient = distance > 0 ? Eigen::Vector3d(sign * (p - nearest.point) / distance) : Eigen::Vector3d::Zero();
  return sign * distance;
}

double MeshShape::signedDistance(const Eigen::Vector3d& p) const {
  const TriangleBvh& boundary = impl_->hull_bvh.empty() ? impl_->surface_bvh : impl_->hull_bvh;
  const double distance = std::sqrt(boundary.nearest(p).squared_distance);
  return impl_->inside(p) ? -distance : distance;
}

std::vector<Eigen::Vector3d> MeshShape::sampleSurface(size_t count, uint64_t seed,
                                                      std::vector<Eigen::Vector3d>& normals) const {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(count);
  normals.clear();
  normals.reserve(count);
  const auto& cdf = impl_->area_cdf;
  const double total = cdf.back();
  for (size_t s = 0; s < count; ++s) {
    const double u = uniform01(rng) * total;
    size_t f = static_cast<size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    if (f >= cdf.size()) f = cdf.size() - 1;
    const auto& t = impl_->surface.triangles[f];
    // Uniform on the triangle: the square root undoes the area growth towards the far edge.
    const double r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);
    samples.push_back((1 - r1) * impl_->surface.vertices[t[0]] + r1 * (1 - r2) * impl_->surface.vertices[t[1]] +
                      r1 * r2 * impl_->surface.vertices[t[2]]);
    normals.push_back(impl_->face_normals[f]);
  }
  return samples;
}

std::vector<Eigen::Vector3d> MeshShape::sampleSurface(size_t count, uint64_t seed) const {
  std::vector<Eigen::Vector3d> normals;
  return sampleSurface(count, seed, normals);
}


std::vector<Eigen::Vector3d> MeshShape::Impl::rejectionSample(const Eigen::AlignedBox3d& box, size_t count, uint64_t seed,
                                                             bool want_inside) const {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(count);
  const Eigen::Vector3d size = box.sizes();
  // The accepted fraction is at least volume/box (inside) or 1 - volume/box (outside); a
  // generous cap only guards against a solid that fills nothing of its box.
  const size_t max_tries = 10000 * count + 1000000;
  for (size_t tries = 0; samples.size() < count; ++tries) {
    if (tries >= max_tries)
      throw Error(ErrorKind::Internal, name, "", "rejection sampling found too few points");
    const Eigen::Vector3d p = box.min() + Eigen::Vector3d(uniform01(rng), uniform01(rng), uniform01(rng)).cwiseProduct(size);
    if (inside(p) == want_inside) samples.push_back(p);
  }
  return samples;
}

std::vector<Eigen::Vector3d> MeshShape::sampleInterior(size_t count, uint64_t seed) const {
  return impl_->rejectionSample(impl_->bounds, count, seed, true);
}

std::vector<Eigen::Vector3d> MeshShape::sampleExterior(size_t count, double padding, uint64_t seed) const {
  Eigen::AlignedBox3d box = impl_->bounds;
  const double pad = std::max(padding, 0.0);
  box.min() -= Eigen::Vector3d::Constant(pad);
  box.max() += Eigen::Vector3d::Constant(pad);
  return impl_->rejectionSample(box, count, seed, false);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> MeshShape::principalAxis() const { return impl_->principal; }

std::vector<uint8_t> insideMany(const MeshShape& shape, const std::vector<Eigen::Vector3d>& points) {
  std::vector<uint8_t> result(points.size());
  for (size_t i = 0; i < points.size(); ++i) result[i] = shape.inside(points[i]) ? 1 : 0;
  return result;
}

}  // namespace sg::geometry
