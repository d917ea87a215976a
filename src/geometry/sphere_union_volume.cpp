// sphereUnionVolume (declared in mesh_shape.h): stratified sampling of a sphere union against
// a solid, for the volume_ratio and excess_ratio metrics.
#include <algorithm>
#include <cmath>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::geometry {

namespace {
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

UnionVolume sphereUnionVolume(const MeshShape& shape, const std::vector<Eigen::Vector3d>& centers,
                              const std::vector<double>& radii, size_t samples, uint64_t seed) {
  if (centers.size() != radii.size())
    throw Error(ErrorKind::Internal, shape.name(), "", "sphereUnionVolume: centers and radii differ in count");
  UnionVolume result;
  Eigen::AlignedBox3d box;
  std::vector<size_t> spheres;
  for (size_t i = 0; i < centers.size(); ++i) {
    if (!(radii[i] > 0) || !centers[i].allFinite()) continue;
    spheres.push_back(i);
    box.extend(centers[i] - Eigen::Vector3d::Constant(radii[i]));
    box.extend(centers[i] + Eigen::Vector3d::Constant(radii[i]));
  }
  if (spheres.empty() || samples == 0) return result;

  // One jittered point per cell of a grid with near-cubic cells and about `samples` cells:
  // stratification cuts the error of plain Monte Carlo to what the boundary cells contribute.
  const Eigen::Vector3d extent = box.sizes();
  const double box_volume = extent.prod();
  const double target_cell = std::cbrt(box_volume / static_cast<double>(samples));
  const Eigen::Vector3i dims = (extent.array() / target_cell).round().cast<int>().max(1);
  const Eigen::Vector3d cell = extent.cwiseQuotient(dims.cast<double>());
  const double cell_volume = cell.prod();

  // Buckets of candidate spheres per slab of the grid along its longest axis keep the
  // per-point test short when there are many spheres.
  int axis;
  extent.maxCoeff(&axis);
  const int slabs = std::min(dims[axis], 64);
  const double slab_width = extent[axis] / slabs;
  std::vector<std::vector<size_t>> slab_spheres(slabs);
  for (size_t i : spheres) {
    const int lo = std::clamp(static_cast<int>((centers[i][axis] - radii[i] - box.min()[axis]) / slab_width), 0, slabs - 1);
    const int hi = std::clamp(static_cast<int>((centers[i][axis] + radii[i] - box.min()[axis]) / slab_width), 0, slabs - 1);
    for (int s = lo; s <= hi; ++s) slab_spheres[s].push_back(i);
  }

  std::mt19937_64 rng(seed);
  std::vector<Eigen::Vector3d> in_union;
  for (int k = 0; k < dims.z(); ++k)
    for (int j = 0; j < dims.y(); ++j)
      for (int i = 0; i < dims.x(); ++i) {
        const Eigen::Vector3d jitter(uniform01(rng), uniform01(rng), uniform01(rng));
        const Eigen::Vector3d p = box.min() + (Eigen::Vector3d(i, j, k) + jitter).cwiseProduct(cell);
        const int slab = std::clamp(static_cast<int>((p[axis] - box.min()[axis]) / slab_width), 0, slabs - 1);
        for (size_t s : slab_spheres[slab])
          if ((p - centers[s]).squaredNorm() <= radii[s] * radii[s]) {
            in_union.push_back(p);
            break;
          }
      }
  const std::vector<uint8_t> inside = insideMany(shape, in_union);
  const size_t inside_count = static_cast<size_t>(std::count(inside.begin(), inside.end(), uint8_t{1}));
  result.union_volume = static_cast<double>(in_union.size()) * cell_volume;
  result.inside_volume = static_cast<double>(inside_count) * cell_volume;
  result.outside_volume = static_cast<double>(in_union.size() - inside_count) * cell_volume;
  return result;
}

}  // namespace sg::geometry
