#include "sphereguard/fit/link_fitter.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>

#include "sphereguard/common/error.h"
#include "sphereguard/fit/coverage_samples.h"
#include "sphereguard/fit/cylinder_model.h"

// The method: k-means++ starts and the cylinder model, screened by coarse LD_MMA rounds (the
// better half going on after each); the best 2 refined jointly (centers and radii) with the
// last rounds on a lattice of the surface; then 2 swaps of the smallest sphere. The runs
// that chose it: docs/fit_experiments.md.
namespace sg::fit {

namespace {
// A set past the cap (the optimizer could not meet it, or the cover grew it) ranks as if a
// shell of ten times the overshoot covered the link: behind every set that meets it.
constexpr double kOverCapPricePerArea = 10;
// The soft maximum of the spheres' protrusion bounds exceeds the largest by at most
// ln(n)/this: 1 mm for 8 spheres.
constexpr double kSoftMaxSharpness = 2000;  // [1/m]
// Levels this far below the largest weigh less than e^-12 in the soft maximum.
constexpr double kSoftMaxReach = 12 / kSoftMaxSharpness;  // [m]
}  // namespace

const char* centerOptimizerName(CenterOptimizer optimizer) {
  switch (optimizer) {
    case CenterOptimizer::Sbplx: return "LN_SBPLX";
    case CenterOptimizer::Bobyqa: return "LN_BOBYQA";
    case CenterOptimizer::NelderMead: return "LN_NELDERMEAD";
    case CenterOptimizer::Cobyla: return "LN_COBYLA";
    case CenterOptimizer::Praxis: return "LN_PRAXIS";
    case CenterOptimizer::None: return "none";
  }
  return "?";
}

const char* jointOptimizerName(JointOptimizer optimizer) {
  switch (optimizer) {
    case JointOptimizer::None: return "none";
    case JointOptimizer::Lbfgs: return "LD_LBFGS";
    case JointOptimizer::Mma: return "LD_MMA";
    case JointOptimizer::Slsqp: return "LD_SLSQP";
  }
  return "?";
}

namespace {

nlopt_algorithm nloptAlgorithm(CenterOptimizer optimizer) {
  switch (optimizer) {
    case CenterOptimizer::Bobyqa: return NLOPT_LN_BOBYQA;
    case CenterOptimizer::NelderMead: return NLOPT_LN_NELDERMEAD;
    case CenterOptimizer::Cobyla: return NLOPT_LN_COBYLA;
    case CenterOptimizer::Praxis: return NLOPT_LN_PRAXIS;
    default: return NLOPT_LN_SBPLX;
  }
}

// Points as three flat arrays: the inner loops run over tens of thousands of them.
struct PointArrays {
  std::vector<double> x, y, z;
  size_t size() const { return x.size(); }
  void push(const Eigen::Vector3d& p) {
    x.push_back(p.x());
    y.push_back(p.y());
    z.push_back(p.z());
  }
};

// A run of exterior points from one block of the grid, with a sphere around their
// positions: a sphere is tested against that before any of the points.
struct ExteriorBlock {
  size_t begin = 0, end = 0;
  double x = 0, y = 0, z = 0, radius = 0;
};

// A sphere that reaches into a block, with what the per-point test needs precomputed.
struct ReachingSphere {
  double x, y, z;
  double outer, outer2;  // r + half the ramp, squared
  double inner2;         // (r − half)², or −1 when r < half (no point is deeper than the ramp)
  int index;
};

// The spheres that reach into a block (with the ramp's half width), written to `reach`;
// true instead when one sphere holds the whole block deeper than the half width, so that
// every point of it counts fully (and carries no gradient).
bool spheresReaching(const ExteriorBlock& block, const double* c, const double* r, int k, double half,
                     std::vector<ReachingSphere>& reach) {
  reach.clear();
  for (int i = 0; i < k; ++i) {
    const double outer = r[i] + half + block.radius;
    if (outer <= 0) continue;
    const double dx = c[3 * i] - block.x, dy = c[3 * i + 1] - block.y, dz = c[3 * i + 2] - block.z;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= outer * outer) continue;
    const double inner = r[i] - half - block.radius;
    if (inner > 0 && d2 <= inner * inner) return true;
    const double point_outer = r[i] + half, point_inner = r[i] - half;
    reach.push_back({c[3 * i], c[3 * i + 1], c[3 * i + 2], point_outer, point_outer * point_outer,
                     point_inner >= 0 ? point_inner * point_inner : -1.0, i});
  }
  return false;
}

// The padded box's grid points outside the solid, block by block, that estimate the
// union's excess volume.
struct ExteriorGrid {
  PointArrays points;
  std::vector<ExteriorBlock> blocks;
  double cell = 0;         // grid spacing
  double cell_volume = 0;
  double ramp = 0;         // width over which a point passes from outside to inside a sphere
};

ExteriorGrid buildExteriorGrid(const geometry::MeshShape& shape, const Eigen::AlignedBox3d& box, size_t points) {
  ExteriorGrid grid;
  const Eigen::Vector3d size = box.sizes();
  grid.cell = std::cbrt(size.prod() / static_cast<double>(std::max<size_t>(points, 1000)));
  const Eigen::Vector3i cells = (size / grid.cell).array().ceil().cast<int>().max(1);
  grid.cell_volume = grid.cell * grid.cell * grid.cell;
  // A ramp of one cell: 1.26-2 cells blurred the optimum, and a finer grid with its
  // narrower ramp made the objective rougher (both no better on the Panda).
  grid.ramp = grid.cell;
  std::vector<Eigen::Vector3d> all;
  all.reserve(static_cast<size_t>(cells.prod()));
  for (int ix = 0; ix < cells.x(); ++ix)
    for (int iy = 0; iy < cells.y(); ++iy)
      for (int iz = 0; iz < cells.z(); ++iz)
        all.push_back(box.min() + grid.cell * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5));
  const std::vector<uint8_t> inside = geometry::insideMany(shape, all);
  // Blocks of 4×4×4 cells: small enough that most spheres miss most blocks.
  constexpr int kBlock = 4;
  for (int bx = 0; bx < cells.x(); bx += kBlock)
    for (int by = 0; by < cells.y(); by += kBlock)
      for (int bz = 0; bz < cells.z(); bz += kBlock) {
        ExteriorBlock block;
        block.begin = grid.points.size();
        Eigen::AlignedBox3d bounds;
        for (int ix = bx; ix < std::min(bx + kBlock, cells.x()); ++ix)
          for (int iy = by; iy < std::min(by + kBlock, cells.y()); ++iy)
            for (int iz = bz; iz < std::min(bz + kBlock, cells.z()); ++iz) {
              const size_t j = (static_cast<size_t>(ix) * cells.y() + iy) * cells.z() + iz;
              if (inside[j]) continue;
              grid.points.push(all[j]);
              bounds.extend(all[j]);
            }
        block.end = grid.points.size();
        if (block.end == block.begin) continue;
        const Eigen::Vector3d center = bounds.center();
        block.x = center.x();
        block.y = center.y();
        block.z = center.z();
        block.radius = 0.5 * bounds.sizes().norm();
        grid.blocks.push_back(block);
      }
  return grid;
}

}  // namespace

struct LinkFitter::Impl {
  const geometry::MeshShape* shape = nullptr;
  LinkFitOptions options;
  LinkCylinder cylinder;
  std::vector<Eigen::Vector3d> sample_points;  // coverage samples (area, vertices, rims)
  PointArrays samples;
  double sample_area = 0;                      // surface area each coverage sample stands for
  std::vector<Eigen::Vector3d> lattice_points; // the last joint rounds' cover (options.refine_samples)
  PointArrays lattice;
  double lattice_area = 0;
  ExteriorGrid grid;          // estimates excess volume (options.volume_points)
  ExteriorGrid coarse_grid;   // the same at a quarter of the points, for the coarse joint rounds
  Eigen::AlignedBox3d box;    // where centers may go
  double scale = 1;           // link size (box diagonal)
  double protrusion_cap = 0;  // [m] 0: no cap on the spheres' protrusion
  double level_price = 0;     // [m³/m] Balanced's price of the largest protrusion (JointObjective::protrusionTerms)
};

namespace {

// Given centers, the smallest radii the coverage requirement allows under a greedy
// assignment: each sample goes to the sphere that needs the least growth to take it.
// Start from the nearest-center assignment; each pass only shrinks radii (a sample is
// reassigned to a sphere that already covers it), so every sample stays covered.
struct RadiusSolver {
  const PointArrays& samples;
  int k = 0;
  std::vector<double> dist;   // [j * k + i]
  std::vector<int> owner;
  std::vector<double> radii, next;

  RadiusSolver(const PointArrays& s, int spheres) : samples(s), k(spheres) {
    dist.resize(samples.size() * static_cast<size_t>(k));
    owner.resize(samples.size());
    radii.resize(static_cast<size_t>(k));
    next.resize(static_cast<size_t>(k));
  }

  // `bias` (k values, may be null) weights the first assignment (argmin_i ‖s−c_i‖ − bias_i,
  // an additively weighted Voronoi partition): it lets the optimizer trade surface between
  // neighbouring spheres, which moving the centers alone does poorly.
  const std::vector<double>& solve(const double* centers, const double* bias = nullptr) {
    const size_t n = samples.size();
    std::fill(radii.begin(), radii.end(), 0.0);
    for (size_t j = 0; j < n; ++j) {
      double* row = &dist[j * static_cast<size_t>(k)];
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < k; ++i) {
        const double dx = samples.x[j] - centers[3 * i], dy = samples.y[j] - centers[3 * i + 1],
                     dz = samples.z[j] - centers[3 * i + 2];
        row[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double weighted = bias != nullptr ? row[i] - bias[i] : row[i];
        if (weighted < best_d) {
          best_d = weighted;
          best = i;
        }
      }
      owner[j] = best;
      radii[static_cast<size_t>(best)] = std::max(radii[static_cast<size_t>(best)], row[best]);
    }
    for (int pass = 0; pass < 6; ++pass) {
      std::fill(next.begin(), next.end(), 0.0);
      for (size_t j = 0; j < n; ++j) {
        const double* row = &dist[j * static_cast<size_t>(k)];
        int best = owner[j];
        double best_gap = row[best] - radii[static_cast<size_t>(best)];
        for (int i = 0; i < k; ++i) {
          const double gap = row[i] - radii[static_cast<size_t>(i)];
          if (gap < best_gap) {
            best_gap = gap;
            best = i;
          }
        }
        owner[j] = best;
        next[static_cast<size_t>(best)] = std::max(next[static_cast<size_t>(best)], row[best]);
      }
      const bool unchanged = next == radii;
      radii.swap(next);
      if (unchanged) break;
    }
    return radii;
  }
};

// The grid only spans the padded box; what a sphere puts beyond a face of the box is
// counted as the cap it pushes through that face (π h²(3r − h)/3 for a cap of height h;
// caps through two faces overlap at the box's edges, and caps of several spheres overlap,
// so this overcounts a little where it matters at all: few spheres on a slender link).
// `grad` (4k values, centers then radii, may be null) receives its derivatives.
double beyondBoxVolume(const Eigen::AlignedBox3d& box, const double* c, const double* r, int k, double* grad) {
  double total = 0;
  for (int i = 0; i < k; ++i) {
    if (!(r[i] > 0)) continue;
    for (int d = 0; d < 3; ++d)
      for (const int side : {-1, 1}) {
        const double face = side > 0 ? box.max()[d] : box.min()[d];
        const double h = std::min(2 * r[i], side * (c[3 * i + d] - face) + r[i]);
        if (h <= 0) continue;
        total += std::numbers::pi * h * h * (3 * r[i] - h) / 3;
        if (grad != nullptr) {
          // dV/dh = π h (2r − h) (the cap's base disk), dh/dc = side, dh/dr = 1, ∂V/∂r = π h².
          const double base = std::numbers::pi * h * (2 * r[i] - h);
          grad[3 * i + d] += side * base;
          grad[3 * k + i] += base + std::numbers::pi * h * h;
        }
      }
  }
  return total;
}

// Excess volume of the union on the exterior grid, each point counted by how much of its
// cell the union overlaps (a linear ramp over one cell), so the objective is continuous in
// the centers and radii instead of stepping as a sphere crosses a grid point; plus what
// the spheres put beyond the grid's box. The union's membership is taken from the sphere
// that reaches a point deepest (its ramp carries the gradient). `grad` (4k values, may be
// null) is added to; `reach` is scratch.
double excessVolume(const LinkFitter::Impl& impl, const ExteriorGrid& grid, const double* c, const double* r, int k,
                    double* grad, std::vector<ReachingSphere>& reach) {
  const double h = grid.ramp, inv_h = 1.0 / h, half = 0.5 * h, w = grid.cell_volume;
  const PointArrays& e = grid.points;
  double excess = 0;
  for (const ExteriorBlock& block : grid.blocks) {
    if (spheresReaching(block, c, r, k, half, reach)) {
      excess += static_cast<double>(block.end - block.begin);
      continue;
    }
    if (reach.empty()) continue;
    for (size_t j = block.begin; j < block.end; ++j) {
      double m = 0, md = 0;
      int arg = -1;
      for (const ReachingSphere& sphere : reach) {
        const double dx = e.x[j] - sphere.x, dy = e.y[j] - sphere.y, dz = e.z[j] - sphere.z;
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 >= sphere.outer2) continue;
        if (d2 <= sphere.inner2) {  // deeper than the ramp: fully inside
          m = 1;
          arg = -1;
          break;
        }
        const double d = std::sqrt(d2);
        const double mi = (sphere.outer - d) * inv_h;
        if (mi > m) {
          m = mi;
          md = d;
          arg = sphere.index;
        }
      }
      excess += m;
      if (grad != nullptr && arg >= 0) {
        const double g = w / h;
        grad[3 * k + arg] += g;
        if (md > 1e-15) {
          grad[3 * arg] += g * (e.x[j] - c[3 * arg]) / md;
          grad[3 * arg + 1] += g * (e.y[j] - c[3 * arg + 1]) / md;
          grad[3 * arg + 2] += g * (e.z[j] - c[3 * arg + 2]) / md;
        }
      }
    }
  }
  return excess * w + beyondBoxVolume(impl.box, c, r, k, grad);
}

double exteriorVolume(const LinkFitter::Impl& impl, const double* centers, const double* radii, int k) {
  std::vector<ReachingSphere> reach;
  return excessVolume(impl, impl.grid, centers, radii, k, nullptr, reach);
}

struct Objective {
  const LinkFitter::Impl& impl;
  RadiusSolver solver;
  int k;
  int evaluations = 0;
  Objective(const LinkFitter::Impl& i, int spheres) : impl(i), solver(i.samples, spheres), k(spheres) {}
  // x: 3k center coordinates, then k assignment biases.
  double operator()(const double* x) {
    ++evaluations;
    const double* centers = x;
    const auto& radii = solver.solve(centers, x + 3 * k);
    return exteriorVolume(impl, centers, radii.data(), k);
  }
};

double nloptObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free algorithms only
  return (*static_cast<Objective*>(data))(x);
}

// Runs one local optimization from `x` (in place); returns the objective at the result.
double refine(Objective& objective, std::vector<double>& x, CenterOptimizer optimizer, int max_evaluations,
              double step) {
  const unsigned dim = static_cast<unsigned>(x.size());
  nlopt_opt opt = nlopt_create(nloptAlgorithm(optimizer), dim);
  std::vector<double> lower(dim), upper(dim);
  const unsigned centers = 3 * static_cast<unsigned>(objective.k);
  const double bias_range = 0.5 * objective.impl.scale;
  for (unsigned d = 0; d < dim; ++d) {
    lower[d] = d < centers ? objective.impl.box.min()[d % 3] : -bias_range;
    upper[d] = d < centers ? objective.impl.box.max()[d % 3] : bias_range;
    x[d] = std::clamp(x[d], lower[d], upper[d]);
  }
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, nloptObjective, &objective);
  nlopt_set_maxeval(opt, max_evaluations);
  nlopt_set_xtol_abs1(opt, 1e-5 * objective.impl.scale);
  nlopt_set_initial_step1(opt, step);
  double value = 0;
  const nlopt_result result = nlopt_optimize(opt, x.data(), &value);
  nlopt_destroy(opt);
  if (result < 0) value = objective(x.data());  // failed runs leave x at their best point or the start
  return value;
}

// Joint refinement of centers and radii: F = excess(c, r) + μ/2 Σ_j a·max(0, gap_j)², where
// gap_j = min_i(‖s_j − c_i‖ − r_i) and a the area per point. With radii free the optimizer
// can trade a little gap for a lot of volume; raising μ round by round leaves gaps of a
// few tenths of a millimetre at isolated points, and the exact cover is restored
// afterwards by growing radii.
struct JointObjective {
  const LinkFitter::Impl& impl;
  int k;
  double mu = 1;
  const ExteriorGrid* grid = nullptr;    // the excess volume's grid this round
  const PointArrays* samples = nullptr;  // the points that must be covered this round
  double sample_area = 0;                // area each of them stands for
  std::vector<int> last_cover;           // per point, the sphere that covered it last (a hint)
  std::vector<ReachingSphere> reach;     // scratch: the spheres reaching into a block
  // Per sphere (protrusionTerms): its protrusion bound; the center and signed distance last
  // computed exactly, with ∇sd there; how far the center has moved since; whether this
  // evaluation computed it.
  std::vector<double> levels;
  std::vector<Eigen::Vector3d> known_centers, directions;
  std::vector<double> known_distances, moved;
  std::vector<uint8_t> known, fresh;
  int evaluations = 0;
  JointObjective(const LinkFitter::Impl& i, int spheres)
      : impl(i),
        k(spheres),
        levels(static_cast<size_t>(spheres)),
        known_centers(static_cast<size_t>(spheres)),
        directions(static_cast<size_t>(spheres)),
        known_distances(static_cast<size_t>(spheres), 0.0),
        moved(static_cast<size_t>(spheres)),
        known(static_cast<size_t>(spheres), 0),
        fresh(static_cast<size_t>(spheres), 0) {}

  void use(const PointArrays& points, double area) {
    samples = &points;
    sample_area = area;
    last_cover.assign(points.size(), 0);
  }

  // How far each sphere stands proud of the surface, bounded: sphere i reaches at most
  // l_i = r_i + sd(c_i) past it (sd the signed distance of its center, negative inside;
  // exact where the solid is convex around the sphere, an upper bound elsewhere). The cap
  // enters as a penalty like the cover's, μ/2 · A · Σ max(0, l_i − cap)², A the link's area;
  // Balanced adds its price of the largest l_i (a soft maximum within about a millimetre):
  // a weighted minimax of the excess volume and the protrusion.
  //
  // The signed distance is 1-Lipschitz: a center that moved by δ since its last exact
  // distance is within ±δ of it. A sphere that can reach neither the cap nor, under
  // Balanced, within kSoftMaxReach of the largest level weighs less than e^-12 in the soft
  // maximum: its last distance stands in, without a gradient, and the query is saved.
  double protrusionTerms(const double* c, const double* r, double* grad) {
    double lower_max = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < k; ++i) {
      const size_t u = static_cast<size_t>(i);
      moved[u] = known[u] ? (Eigen::Vector3d(c[3 * i], c[3 * i + 1], c[3 * i + 2]) - known_centers[u]).norm()
                          : std::numeric_limits<double>::infinity();
      lower_max = std::max(lower_max, r[i] + known_distances[u] - moved[u]);
    }
    double level_max = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < k; ++i) {
      const size_t u = static_cast<size_t>(i);
      const double highest = r[i] + known_distances[u] + moved[u];
      fresh[u] = !(highest <= impl.protrusion_cap && (impl.level_price == 0 || highest < lower_max - kSoftMaxReach));
      if (fresh[u]) {
        known_centers[u] = Eigen::Vector3d(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
        known_distances[u] = impl.shape->signedDistance(known_centers[u], directions[u]);
        known[u] = true;
      }
      levels[u] = r[i] + known_distances[u];
      level_max = std::max(level_max, levels[u]);
    }
    double value = 0;
    const double weight = mu * impl.shape->area();
    // ∂l_i/∂c_i = ∇sd(c_i), ∂l_i/∂r_i = 1; `slope` is ∂(term)/∂l_i.
    auto addSlope = [&](int i, double slope) {
      if (grad == nullptr || !fresh[static_cast<size_t>(i)]) return;
      for (int d = 0; d < 3; ++d) grad[3 * i + d] += slope * directions[static_cast<size_t>(i)][d];
      grad[3 * k + i] += slope;
    };
    for (int i = 0; i < k; ++i) {
      const double over = levels[static_cast<size_t>(i)] - impl.protrusion_cap;
      if (over <= 0) continue;
      value += 0.5 * weight * over * over;
      addSlope(i, weight * over);
    }
    if (impl.level_price > 0) {
      double sum = 0;
      for (int i = 0; i < k; ++i) sum += std::exp(kSoftMaxSharpness * (levels[static_cast<size_t>(i)] - level_max));
      value += impl.level_price * (level_max + std::log(sum) / kSoftMaxSharpness);
      for (int i = 0; i < k; ++i)
        addSlope(i, impl.level_price * std::exp(kSoftMaxSharpness * (levels[static_cast<size_t>(i)] - level_max)) / sum);
    }
    return value;
  }

  double operator()(const double* x, double* grad) {
    ++evaluations;
    const double* c = x;
    const double* r = x + 3 * k;
    if (grad != nullptr) std::fill(grad, grad + 4 * k, 0.0);
    double value = excessVolume(impl, *grid, c, r, k, grad, reach);
    if (impl.protrusion_cap > 0) value += protrusionTerms(c, r, grad);
    const PointArrays& s = *samples;
    const double weight = mu * sample_area;
    for (size_t j = 0; j < s.size(); ++j) {
      // Most points are inside some sphere: try the one that held the point last time
      // first, and take square roots only for the spheres that can still beat the best gap.
      const int hint = last_cover[j];
      {
        const double dx = s.x[j] - c[3 * hint], dy = s.y[j] - c[3 * hint + 1], dz = s.z[j] - c[3 * hint + 2];
        if (r[hint] > 0 && dx * dx + dy * dy + dz * dz <= r[hint] * r[hint]) continue;
      }
      double best = std::numeric_limits<double>::infinity(), best_d = 0;
      int arg = 0;
      bool covered = false;
      for (int i = 0; i < k; ++i) {
        const double dx = s.x[j] - c[3 * i], dy = s.y[j] - c[3 * i + 1], dz = s.z[j] - c[3 * i + 2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (r[i] > 0 && d2 <= r[i] * r[i]) {
          last_cover[j] = i;
          covered = true;
          break;
        }
        const double reach = best + r[i];  // d - r_i < best  ⇔  d < reach
        if (reach <= 0 || d2 >= reach * reach) continue;
        const double d = std::sqrt(d2);
        if (d - r[i] < best) {
          best = d - r[i];
          best_d = d;
          arg = i;
        }
      }
      if (covered) continue;
      value += 0.5 * weight * best * best;
      if (grad != nullptr) {
        const double g = weight * best;
        grad[3 * k + arg] -= g;
        if (best_d > 1e-15) {
          grad[3 * arg] -= g * (s.x[j] - c[3 * arg]) / best_d;
          grad[3 * arg + 1] -= g * (s.y[j] - c[3 * arg + 1]) / best_d;
          grad[3 * arg + 2] -= g * (s.z[j] - c[3 * arg + 2]) / best_d;
        }
      }
    }
    return value;
  }
};

double nloptJointObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  return (*static_cast<JointObjective*>(data))(x, grad);
}

nlopt_algorithm nloptJointAlgorithm(JointOptimizer optimizer) {
  switch (optimizer) {
    case JointOptimizer::Mma: return NLOPT_LD_MMA;
    case JointOptimizer::Slsqp: return NLOPT_LD_SLSQP;
    default: return NLOPT_LD_LBFGS;
  }
}

// min_i(‖p_j − c_i‖ − r_i) for x = (3k centers, k radii).
double flatGap(const PointArrays& points, size_t j, const double* x, int k) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < k; ++i) {
    const double dx = points.x[j] - x[3 * i], dy = points.y[j] - x[3 * i + 1], dz = points.z[j] - x[3 * i + 2];
    best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz) - x[3 * k + i]);
  }
  return best;
}

// The points whose gap exceeds -margin: while the union moves by less than the margin
// only they can come uncovered, so only they need to enter the objective.
PointArrays nearBoundary(const PointArrays& points, const std::vector<double>& x, int k, double margin) {
  PointArrays near;
  for (size_t j = 0; j < points.size(); ++j)
    if (flatGap(points, j, x.data(), k) > -margin) near.push({points.x[j], points.y[j], points.z[j]});
  return near;
}

// Grows radii so every point is covered: each uncovered point grows the sphere that needs
// the least growth, among those that stay within the protrusion cap (r + sd(c) ≤ cap) if
// any can, else among all.
void coverPoints(const LinkFitter::Impl& impl, const std::vector<Eigen::Vector3d>& points, std::vector<Sphere>& spheres) {
  const bool capped = impl.protrusion_cap > 0;
  std::vector<double> depth_room;  // per sphere, cap − sd(c): the radius it may grow to
  if (capped)
    for (const auto& s : spheres) depth_room.push_back(impl.protrusion_cap - impl.shape->signedDistance(s.center));
  for (const auto& p : points) {
    int nearest = -1;
    const double gap = unionGap(p, spheres, nearest);
    if (!(gap > 0)) continue;
    int chosen = nearest;
    if (capped && spheres[static_cast<size_t>(nearest)].radius + gap > depth_room[static_cast<size_t>(nearest)]) {
      double least = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < spheres.size(); ++i) {
        const double needed = (p - spheres[i].center).norm();
        if (needed <= depth_room[i] && needed - spheres[i].radius < least) {
          least = needed - spheres[i].radius;
          chosen = static_cast<int>(i);
        }
      }
    }
    Sphere& grown = spheres[static_cast<size_t>(chosen)];
    if (chosen == nearest)
      grown.radius += gap;
    else
      grown.radius = std::max(grown.radius, (p - grown.center).norm());
  }
}

std::vector<double> flatSpheres(const std::vector<Sphere>& spheres) {
  const size_t k = spheres.size();
  std::vector<double> x(4 * k);
  for (size_t i = 0; i < k; ++i) {
    for (int d = 0; d < 3; ++d) x[3 * i + static_cast<size_t>(d)] = spheres[i].center[d];
    x[3 * k + i] = spheres[i].radius;
  }
  return x;
}

std::vector<Sphere> unflatSpheres(const std::vector<double>& x) {
  const size_t k = x.size() / 4;
  std::vector<Sphere> spheres(k);
  for (size_t i = 0; i < k; ++i) spheres[i] = {Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]), x[3 * k + i]};
  return spheres;
}

// A sphere that lost all its points to its neighbours adds nothing.
void dropEmpty(std::vector<Sphere>& spheres) {
  spheres.erase(std::remove_if(spheres.begin(), spheres.end(), [](const Sphere& s) { return !(s.radius > 0); }),
                spheres.end());
}

// The joint refinement in two stages over one state x (3k centers, then k radii): the
// coarse rounds move the spheres far and see the coverage samples; the lattice rounds move
// them little and see the lattice points near the union's boundary. μ in 1/m.
class JointRefinement {
 public:
  JointRefinement(const LinkFitter::Impl& impl, const std::vector<Sphere>& start, double effort)
      : impl_(impl), k_(static_cast<int>(start.size())), x_(flatSpheres(start)), objective_(impl, k_) {
    const unsigned dim = static_cast<unsigned>(x_.size());
    lower_.resize(dim);
    upper_.resize(dim);
    for (unsigned d = 0; d < dim; ++d) {
      const bool center = d < 3u * static_cast<unsigned>(k_);
      lower_[d] = center ? impl.box.min()[d % 3] : 0.0;
      upper_[d] = center ? impl.box.max()[d % 3] : impl.scale;
      x_[d] = std::clamp(x_[d], lower_[d], upper_[d]);
    }
    budget_ = std::max(20, static_cast<int>(effort * (impl.options.joint_evaluations + 10 * static_cast<int>(dim))));
  }

  static constexpr int kCoarseRounds = 3;
  // Coarse round `round` (0, 1, 2), on the coverage samples and the coarse grid.
  void coarse(int round) {
    static constexpr double kMu[kCoarseRounds] = {2e2, 2e3, 2e4};
    objective_.grid = &impl_.coarse_grid;
    if (objective_.samples != &impl_.samples) objective_.use(impl_.samples, impl_.sample_area);
    run(kMu[round]);
  }

  void fine() {
    // Half a grid cell: the last rounds move the boundary by less than that.
    objective_.grid = &impl_.grid;
    const double margin = 0.5 * impl_.grid.ramp;
    for (double mu : {1e5, 1e6, 1e7}) {
      const PointArrays near = nearBoundary(impl_.lattice, x_, k_, margin);
      objective_.use(near, impl_.lattice_area);
      run(mu);
    }
    objective_.samples = nullptr;
  }

  // The spheres, covering every coverage sample (and, after fine(), every lattice point).
  std::vector<Sphere> covered(bool lattice) const {
    std::vector<Sphere> spheres = unflatSpheres(x_);
    dropEmpty(spheres);
    coverPoints(impl_, impl_.sample_points, spheres);
    if (lattice) coverPoints(impl_, impl_.lattice_points, spheres);
    return spheres;
  }
  int evaluations() const { return objective_.evaluations; }

 private:
  void run(double mu) {
    objective_.mu = mu;
    const unsigned dim = static_cast<unsigned>(x_.size());
    nlopt_opt opt = nlopt_create(nloptJointAlgorithm(impl_.options.joint), dim);
    nlopt_set_lower_bounds(opt, lower_.data());
    nlopt_set_upper_bounds(opt, upper_.data());
    nlopt_set_min_objective(opt, nloptJointObjective, &objective_);
    nlopt_set_maxeval(opt, budget_);
    nlopt_set_ftol_rel(opt, 1e-7);
    double value = 0;
    std::vector<double> trial = x_;
    const nlopt_result result = nlopt_optimize(opt, trial.data(), &value);
    nlopt_destroy(opt);
    if (result > 0 || result == NLOPT_ROUNDOFF_LIMITED) x_ = trial;
  }

  const LinkFitter::Impl& impl_;
  int k_;
  std::vector<double> x_, lower_, upper_;
  JointObjective objective_;
  int budget_ = 20;
};

// The centers of a sphere set, 3 coordinates each.
std::vector<double> flatCenters(const std::vector<Sphere>& spheres) {
  std::vector<double> x;
  for (const auto& s : spheres) x.insert(x.end(), {s.center.x(), s.center.y(), s.center.z()});
  return x;
}

// k-means++ seeding and Lloyd iterations on the coverage samples: clusters of the surface
// are a natural start for one sphere each.
std::vector<double> kMeansCenters(const std::vector<Eigen::Vector3d>& points, int k, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  const size_t n = points.size();
  std::vector<Eigen::Vector3d> centers;
  centers.push_back(points[static_cast<size_t>(rng() % n)]);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centers.size()) < k) {
    double sum = 0;
    for (size_t j = 0; j < n; ++j) {
      d2[j] = std::min(d2[j], (points[j] - centers.back()).squaredNorm());
      sum += d2[j];
    }
    double pick = uniform() * sum;
    size_t chosen = n - 1;
    for (size_t j = 0; j < n; ++j) {
      pick -= d2[j];
      if (pick <= 0) {
        chosen = j;
        break;
      }
    }
    centers.push_back(points[chosen]);
  }
  std::vector<int> owner(n, 0);
  for (int iteration = 0; iteration < 20; ++iteration) {
    std::vector<Eigen::Vector3d> sum(static_cast<size_t>(k), Eigen::Vector3d::Zero());
    std::vector<int> count(static_cast<size_t>(k), 0);
    for (size_t j = 0; j < n; ++j) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < k; ++i) {
        const double d = (points[j] - centers[static_cast<size_t>(i)]).squaredNorm();
        if (d < best) {
          best = d;
          owner[j] = i;
        }
      }
      sum[static_cast<size_t>(owner[j])] += points[j];
      ++count[static_cast<size_t>(owner[j])];
    }
    for (int i = 0; i < k; ++i)
      if (count[static_cast<size_t>(i)] > 0) centers[static_cast<size_t>(i)] = sum[static_cast<size_t>(i)] / count[static_cast<size_t>(i)];
  }
  std::vector<double> x;
  for (const auto& c : centers) x.insert(x.end(), {c.x(), c.y(), c.z()});
  return x;
}

// A start for n spheres from a fit with n-1: the sphere covering the most spread-out part
// of the surface is replaced by two, along that part's principal direction.
std::vector<double> splitStart(const LinkFitter::Impl& impl, const std::vector<Sphere>& previous) {
  const int k = static_cast<int>(previous.size());
  std::vector<std::vector<Eigen::Vector3d>> owned(static_cast<size_t>(k));
  for (const auto& p : impl.sample_points) {
    int nearest = 0;
    unionGap(p, previous, nearest);
    owned[static_cast<size_t>(nearest)].push_back(p);
  }
  int widest = 0;
  double widest_spread = -1;
  Eigen::Vector3d widest_mean = Eigen::Vector3d::Zero(), widest_axis = Eigen::Vector3d::UnitX();
  for (int i = 0; i < k; ++i) {
    const auto& pts = owned[static_cast<size_t>(i)];
    if (pts.size() < 2) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    cov /= static_cast<double>(pts.size());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const double spread = eig.eigenvalues()(2);
    if (spread > widest_spread) {
      widest_spread = spread;
      widest = i;
      widest_mean = mean;
      widest_axis = eig.eigenvectors().col(2);
    }
  }
  std::vector<Sphere> spheres = previous;
  const double offset = std::sqrt(std::max(widest_spread, 0.0));
  spheres[static_cast<size_t>(widest)].center = widest_mean + offset * widest_axis;
  Sphere added;
  added.center = widest_mean - offset * widest_axis;
  spheres.push_back(added);
  return flatCenters(spheres);
}

// Whether every center of `a` has one of `b` within `tolerance` and back (any order).
bool sameCenters(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
  if (a.size() != b.size()) return false;
  auto covers = [tolerance](const std::vector<double>& from, const std::vector<double>& to) {
    for (size_t i = 0; i < from.size(); i += 3) {
      bool near = false;
      for (size_t j = 0; j < to.size() && !near; j += 3)
        near = Eigen::Vector3d(from[i] - to[j], from[i + 1] - to[j + 1], from[i + 2] - to[j + 2]).norm() <= tolerance;
      if (!near) return false;
    }
    return true;
  };
  return covers(a, b) && covers(b, a);
}

// Spheres at the given centers with the smallest radii that cover the coverage samples
// (`bias` as in RadiusSolver::solve).
std::vector<Sphere> coveringSpheres(const LinkFitter::Impl& impl, const std::vector<double>& centers,
                                    const double* bias = nullptr) {
  const int k = static_cast<int>(centers.size() / 3);
  RadiusSolver solver(impl.samples, k);
  const std::vector<double>& radii = solver.solve(centers.data(), bias);
  std::vector<Sphere> spheres;
  for (int i = 0; i < k; ++i)
    spheres.push_back({Eigen::Vector3d(centers[3 * i], centers[3 * i + 1], centers[3 * i + 2]), radii[static_cast<size_t>(i)]});
  return spheres;
}

// The derivative-free center search: the best centers over the starts (and a restart from
// them), with the radii its assignment gives.
std::vector<Sphere> centerSearch(const LinkFitter::Impl& impl, std::vector<std::vector<double>> starts, int n,
                                 double effort, int& evaluations) {
  Objective objective(impl, n);
  for (auto& x : starts) x.resize(static_cast<size_t>(4 * n), 0.0);  // biases start at 0
  const int budget = std::max(20, static_cast<int>(effort * impl.options.evaluations_per_variable * 4 * n));
  // A step of about a sphere's spacing lets the simplex explore before it contracts.
  const double step = std::max(impl.cylinder.length / n, impl.cylinder.radius) * 0.3 + 1e-6;
  std::vector<double> best;
  double best_value = std::numeric_limits<double>::infinity();
  for (auto& x : starts) {
    const double value = refine(objective, x, impl.options.optimizer, budget, step);
    if (value < best_value) {
      best_value = value;
      best = x;
    }
  }
  // A restart from the best point with a smaller step: simplex methods stall on the
  // objective's kinks, and a fresh simplex often moves on.
  std::vector<double> x = best;
  if (refine(objective, x, impl.options.optimizer, budget / 2, step * 0.25) < best_value) best = x;
  evaluations += objective.evaluations;
  const std::vector<double> centers(best.begin(), best.begin() + 3 * n);
  return coveringSpheres(impl, centers, best.data() + 3 * n);
}

}  // namespace

LinkFitter::LinkFitter(const geometry::MeshShape& shape, const LinkFitOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.shape = &shape;
  impl.options = options;
  impl.cylinder = measureLinkCylinder(shape);
  impl.sample_points = coverageSamples(shape, options.surface_samples, options.seed);
  for (const auto& p : impl.sample_points) impl.samples.push(p);
  impl.sample_area = shape.area() / static_cast<double>(std::max<size_t>(1, impl.sample_points.size()));
  if (options.refine_samples > 0) {
    // An equilateral lattice of spacing s has one point per (√3/2)s² of area.
    const double spacing =
        std::sqrt(2.0 * shape.area() / (std::sqrt(3.0) * static_cast<double>(options.refine_samples)));
    impl.lattice_points = surfaceLattice(shape.surface(), spacing);
  } else {
    impl.lattice_points = impl.sample_points;
  }
  for (const auto& p : impl.lattice_points) impl.lattice.push(p);
  impl.lattice_area = shape.area() / static_cast<double>(std::max<size_t>(1, impl.lattice_points.size()));

  const Eigen::AlignedBox3d bounds = shape.bounds();
  const Eigen::Vector3d extent = bounds.sizes();
  impl.scale = std::max(extent.norm(), 1e-9);
  // Optimized unions stay close to the geometry; the padding catches what bulges out.
  const double padding = 0.15 * extent.maxCoeff() + 1e-6;
  impl.box = Eigen::AlignedBox3d(bounds.min() - Eigen::Vector3d::Constant(padding),
                                 bounds.max() + Eigen::Vector3d::Constant(padding));
  impl.grid = buildExteriorGrid(shape, impl.box, options.volume_points);
  impl.coarse_grid = buildExteriorGrid(shape, impl.box, options.volume_points / 4);
  if (options.method == FitMethod::Optimized && options.objective != FitObjective::Volume) {
    // Balanced without a cap: the cylinder radius, which no sensible fit reaches.
    impl.protrusion_cap = options.max_protrusion > 0                      ? options.max_protrusion
                          : options.objective == FitObjective::Protrusion ? options.protrusion_share * impl.cylinder.radius
                                                                          : impl.cylinder.radius;
    if (options.objective == FitObjective::Balanced) impl.level_price = options.protrusion_price * shape.area();
  }
}

LinkFitter::~LinkFitter() = default;
LinkFitter::LinkFitter(LinkFitter&&) noexcept = default;
LinkFitter& LinkFitter::operator=(LinkFitter&&) noexcept = default;

const std::vector<Eigen::Vector3d>& LinkFitter::samples() const { return impl_->sample_points; }
const geometry::MeshShape& LinkFitter::shape() const { return *impl_->shape; }

double LinkFitter::estimatedExcess(const std::vector<Sphere>& spheres) const {
  const std::vector<double> x = flatCenters(spheres);
  std::vector<double> r;
  for (const auto& s : spheres) r.push_back(s.radius);
  return exteriorVolume(*impl_, x.data(), r.data(), static_cast<int>(spheres.size()));
}

double LinkFitter::estimatedScore(const std::vector<Sphere>& spheres) const {
  const Impl& impl = *impl_;
  const double excess = estimatedExcess(spheres);
  if (!(impl.protrusion_cap > 0)) return excess;
  // The level: the largest protrusion bound r_i + sd(c_i) (JointObjective::protrusionTerms).
  double level = 0;
  for (const auto& s : spheres) level = std::max(level, s.radius + impl.shape->signedDistance(s.center));
  return excess + impl.level_price * level + kOverCapPricePerArea * impl.shape->area() * std::max(0.0, level - impl.protrusion_cap);
}

LinkFit LinkFitter::fit(int n, const std::vector<Sphere>* warm_start, double effort) const {
  const Impl& impl = *impl_;
  n = std::max(1, n);
  LinkFit result;
  if (impl.options.method == FitMethod::Cylinder) {
    result.spheres = cylinderModel(impl.cylinder, n);
    result.excess_volume = estimatedExcess(result.spheres);
    result.score = result.excess_volume;
    result.method = "cylinder";
    return result;
  }

  // Starts: the paper's cylinder model, k-means++ clusterings of the surface (fewer for the
  // cheap fits that compare counts), and a split of a fit with one sphere fewer.
  std::vector<std::vector<double>> starts;
  starts.push_back(flatCenters(cylinderModel(impl.cylinder, n)));
  const int clusterings =
      n > 1 ? std::max(1, static_cast<int>(std::lround(impl.options.starts * std::min(1.0, effort)))) : 0;
  for (int s = 0; s < clusterings; ++s) {
    std::vector<double> centers =
        kMeansCenters(impl.sample_points, n, impl.options.seed + static_cast<uint64_t>(s) * 0x9E3779B97F4A7C15ull);
    // Few spheres, few distinct clusterings: refining the same start twice is wasted.
    const bool seen = std::any_of(starts.begin(), starts.end(), [&](const std::vector<double>& other) {
      return sameCenters(centers, other, 0.02 * impl.scale);
    });
    if (!seen) starts.push_back(std::move(centers));
  }
  if (warm_start != nullptr && static_cast<int>(warm_start->size()) == n - 1 && n > 1)
    starts.push_back(splitStart(impl, *warm_start));
  std::vector<std::vector<Sphere>> candidates;
  for (const auto& centers : starts) candidates.push_back(coveringSpheres(impl, centers));
  result.method = "optimized (NLopt ";
  if (impl.options.optimizer != CenterOptimizer::None) {
    candidates.push_back(centerSearch(impl, starts, n, effort, result.evaluations));
    result.method += std::string(centerOptimizerName(impl.options.optimizer)) + " + ";
  }
  result.method += std::string(jointOptimizerName(impl.options.joint)) + ", " + std::to_string(candidates.size()) + " starts";
  if (impl.protrusion_cap > 0) result.method += std::string(", ") + fitObjectiveName(impl.options.objective);
  if (impl.options.objective == FitObjective::Protrusion || impl.options.max_protrusion > 0) {
    char cap[64];
    std::snprintf(cap, sizeof cap, ", cap %.1f mm", 1e3 * impl.protrusion_cap);
    result.method += cap;
  }
  result.method += ")";

  result.score = std::numeric_limits<double>::infinity();
  auto consider = [&](std::vector<Sphere> spheres) {
    if (spheres.empty()) return;
    const double score = estimatedScore(spheres);
    if (score < result.score) {
      result.score = score;
      result.spheres = std::move(spheres);
    }
  };
  // Screen every start with the coarse rounds, refine the best on the lattice.
  auto refineBest = [&](const std::vector<std::vector<Sphere>>& from, size_t keep) {
    std::vector<std::unique_ptr<JointRefinement>> runs;
    for (const auto& start : from) runs.push_back(std::make_unique<JointRefinement>(impl, start, effort));
    // Successive halving: after each coarse round only the better half of the runs goes on
    // (never fewer than `keep`); a run far behind after one round seldom wins.
    std::vector<size_t> alive(runs.size());
    for (size_t i = 0; i < alive.size(); ++i) alive[i] = i;
    std::vector<std::pair<double, size_t>> ranking;
    for (int round = 0; round < JointRefinement::kCoarseRounds; ++round) {
      ranking.clear();
      for (const size_t i : alive) {
        runs[i]->coarse(round);
        ranking.emplace_back(estimatedScore(runs[i]->covered(false)), i);
      }
      std::sort(ranking.begin(), ranking.end());  // ties to the earlier start: deterministic
      size_t survivors = ranking.size();
      if (round + 1 == JointRefinement::kCoarseRounds)
        survivors = std::min(keep, survivors);
      else if (impl.options.halving)
        survivors = std::min(survivors, std::max(keep, (survivors + 1) / 2));
      alive.clear();
      for (size_t r = 0; r < survivors; ++r) alive.push_back(ranking[r].second);
    }
    for (const size_t i : alive) {
      JointRefinement& run = *runs[i];
      run.fine();
      consider(run.covered(true));
    }
    for (const auto& run : runs) result.evaluations += run->evaluations();
  };
  if (impl.options.joint == JointOptimizer::None) {
    for (auto spheres : candidates) {
      dropEmpty(spheres);
      coverPoints(impl, impl.lattice_points, spheres);
      consider(std::move(spheres));
    }
  } else {
    const size_t keep = effort < 1 ? 1 : static_cast<size_t>(std::max(1, impl.options.refined_starts));
    refineBest(candidates, keep);
    // Spheres the optimizer emptied (their points taken by neighbours) are wasted budget:
    // put them back where the surface is most spread out and refine again.
    if (!result.spheres.empty() && static_cast<int>(result.spheres.size()) < n) {
      std::vector<Sphere> refilled = result.spheres;
      while (static_cast<int>(refilled.size()) < n) refilled = coveringSpheres(impl, splitStart(impl, refilled));
      refineBest({refilled}, 1);
    }
    // Swaps: take out a small sphere (small ones do least for their place), put one back
    // where the surface is most spread out, refine; kept when it is better.
    for (int swap = 0; swap < impl.options.swaps && n > 1 && effort >= 1; ++swap) {
      std::vector<Sphere> moved = result.spheres;
      std::vector<size_t> order(moved.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return moved[a].radius < moved[b].radius; });
      if (static_cast<size_t>(swap) >= order.size()) break;
      moved.erase(moved.begin() + static_cast<long>(order[static_cast<size_t>(swap)]));
      while (static_cast<int>(moved.size()) < n) moved = coveringSpheres(impl, splitStart(impl, moved));
      refineBest({moved}, 1);
    }
  }
  if (result.spheres.empty()) result.spheres = cylinderModel(impl.cylinder, n);

  // The optimizer's cover is tight on its own points; between them the union may dip
  // below the surface, and the certification will grow it. Grow it here for a second,
  // independent sample set, and keep the paper's cylinder model instead when the grown
  // set is no better: an optimized fit is never worse than the baseline.
  coverPoints(impl, coverageSamples(*impl.shape, 2 * impl.options.surface_samples, impl.options.seed ^ 0x51ED270B27FF3E1Dull),
              result.spheres);
  result.score = estimatedScore(result.spheres);
  std::vector<Sphere> baseline = cylinderModel(impl.cylinder, n);
  const double baseline_score = estimatedScore(baseline);
  if (baseline_score <= result.score) {
    result.spheres = std::move(baseline);
    result.score = baseline_score;
    result.method = "optimized (cylinder model kept: no better fit found)";
  }
  result.excess_volume = estimatedExcess(result.spheres);
  return result;
}

}  // namespace sg::fit
