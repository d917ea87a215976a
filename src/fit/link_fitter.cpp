#include "fit/link_fitter.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>

#include "common/error.h"
#include "fit/coverage_samples.h"
#include "fit/cylinder_model.h"

// Choice of the optimizers, on evidence (bench_fit BM_PandaOptimizer and SG_BENCH_JOINT, Panda
// collision meshes, 8 spheres per link, same starts, samples and budgets; total excess ratio
// after certification, independent evaluation):
//   centers (then LD_LBFGS joint): LN_SBPLX 0.502, LN_BOBYQA 0.518, LN_NELDERMEAD 0.491,
//     LN_COBYLA 0.496, LN_PRAXIS 0.491 — within 5% of each other; BOBYQA's quadratic model
//     suffers most from the objective's kinks (base_link 1.09 vs 0.81 with SBPLX), COBYLA is
//     the least even (panda_link6 0.57 vs 0.48). SBPLX is kept: robust on every link.
//   joint centers+radii refinement (after LN_SBPLX): LD_LBFGS 0.502, LD_MMA 0.486 (MMA wins,
//     -3%, best or equal on 7 of 10 links: base_link 0.76 vs 0.81, link3 0.39 vs 0.41);
//     without it the center-only fit reached 0.58 (radii tied to the assignment).
// Default: LN_SBPLX + LD_MMA.
namespace sg::fit {

const char* fitMethodName(FitMethod method) {
  return method == FitMethod::Cylinder ? "cylinder" : "optimized";
}

FitMethod parseFitMethod(const std::string& name) {
  if (name == "optimized") return FitMethod::Optimized;
  if (name == "cylinder") return FitMethod::Cylinder;
  throw Error(ErrorKind::Usage, "--method", name, "unknown fit method (expected optimized or cylinder)");
}

const char* centerOptimizerName(CenterOptimizer optimizer) {
  switch (optimizer) {
    case CenterOptimizer::Sbplx: return "LN_SBPLX";
    case CenterOptimizer::Bobyqa: return "LN_BOBYQA";
    case CenterOptimizer::NelderMead: return "LN_NELDERMEAD";
    case CenterOptimizer::Cobyla: return "LN_COBYLA";
    case CenterOptimizer::Praxis: return "LN_PRAXIS";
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
    case CenterOptimizer::Sbplx: return NLOPT_LN_SBPLX;
    case CenterOptimizer::Bobyqa: return NLOPT_LN_BOBYQA;
    case CenterOptimizer::NelderMead: return NLOPT_LN_NELDERMEAD;
    case CenterOptimizer::Cobyla: return NLOPT_LN_COBYLA;
    case CenterOptimizer::Praxis: return NLOPT_LN_PRAXIS;
  }
  return NLOPT_LN_SBPLX;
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

}  // namespace

struct LinkFitter::Impl {
  const geometry::MeshShape* shape = nullptr;
  LinkFitOptions options;
  LinkCylinder cylinder;
  std::vector<Eigen::Vector3d> sample_points;
  PointArrays samples;
  PointArrays exterior;       // grid points of the padded box outside the solid
  double cell = 0;            // grid spacing
  double cell_volume = 0;
  Eigen::AlignedBox3d box;    // where centers may go
  double scale = 1;           // link size (box diagonal)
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

// Excess volume of the union on the exterior grid, each point counted by how much of its
// cell the union overlaps (a linear ramp over one cell), so the objective is continuous in
// the centers and radii instead of stepping as a sphere crosses a grid point.
double exteriorVolume(const LinkFitter::Impl& impl, const double* centers, const double* radii, int k) {
  const double h = impl.cell, half = 0.5 * impl.cell;
  double outer2[64], inner2[64], outer[64];
  std::vector<double> o2, i2, o;
  double* out2 = outer2;
  double* in2 = inner2;
  double* out = outer;
  if (k > 64) {
    o2.resize(static_cast<size_t>(k));
    i2.resize(static_cast<size_t>(k));
    o.resize(static_cast<size_t>(k));
    out2 = o2.data();
    in2 = i2.data();
    out = o.data();
  }
  for (int i = 0; i < k; ++i) {
    out[i] = radii[i] + half;
    out2[i] = out[i] * out[i];
    const double inner = radii[i] - half;
    in2[i] = inner > 0 ? inner * inner : -1.0;
  }
  const PointArrays& e = impl.exterior;
  double total = 0;
  for (size_t j = 0; j < e.size(); ++j) {
    double m = 0;
    for (int i = 0; i < k; ++i) {
      const double dx = e.x[j] - centers[3 * i], dy = e.y[j] - centers[3 * i + 1], dz = e.z[j] - centers[3 * i + 2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= out2[i]) continue;
      if (d2 <= in2[i]) {
        m = 1;
        break;
      }
      m = std::max(m, (out[i] - std::sqrt(d2)) / h);
    }
    total += m;
  }
  return total * impl.cell_volume;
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

// Joint refinement of centers and radii: F = excess(c, r) + μ Σ_j a·max(0, gap_j)², where
// gap_j = min_i(‖s_j − c_i‖ − r_i) and a the area per sample. With radii free the optimizer
// can trade a little gap for a lot of volume; raising μ round by round drives the gaps to
// a few micrometres, and the exact cover is restored afterwards by growing radii.
struct JointObjective {
  const LinkFitter::Impl& impl;
  int k;
  double mu = 1;
  double sample_area = 0;
  int evaluations = 0;
  JointObjective(const LinkFitter::Impl& i, int spheres)
      : impl(i), k(spheres), sample_area(i.shape->area() / std::max<size_t>(1, i.samples.size())) {}

  double operator()(const double* x, double* grad) {
    ++evaluations;
    const double* c = x;
    const double* r = x + 3 * k;
    if (grad != nullptr) std::fill(grad, grad + 4 * k, 0.0);
    // Excess on the exterior grid, the union's membership taken from the sphere that
    // reaches a point deepest (its ramp carries the gradient).
    const double h = impl.cell, half = 0.5 * h, w = impl.cell_volume;
    const PointArrays& e = impl.exterior;
    double excess = 0;
    for (size_t j = 0; j < e.size(); ++j) {
      double m = 0, md = 0;
      int arg = -1;
      for (int i = 0; i < k; ++i) {
        const double dx = e.x[j] - c[3 * i], dy = e.y[j] - c[3 * i + 1], dz = e.z[j] - c[3 * i + 2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double outer = r[i] + half;
        if (outer <= 0 || d2 >= outer * outer) continue;
        const double d = std::sqrt(d2);
        const double mi = (outer - d) / h;
        if (mi >= 1) {
          m = 1;
          arg = -1;
          break;
        }
        if (mi > m) {
          m = mi;
          md = d;
          arg = i;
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
    double value = excess * w;
    const PointArrays& s = impl.samples;
    const double weight = mu * sample_area;
    for (size_t j = 0; j < s.size(); ++j) {
      double best = std::numeric_limits<double>::infinity(), best_d = 0;
      int arg = 0;
      for (int i = 0; i < k; ++i) {
        const double dx = s.x[j] - c[3 * i], dy = s.y[j] - c[3 * i + 1], dz = s.z[j] - c[3 * i + 2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (d - r[i] < best) {
          best = d - r[i];
          best_d = d;
          arg = i;
        }
      }
      if (best <= 0) continue;
      value += weight * best * best;
      if (grad != nullptr) {
        const double g = 2 * weight * best;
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

// Grows radii so every optimizer sample is covered (each sample grows the sphere that
// needs the least growth).
void coverSamples(const LinkFitter::Impl& impl, std::vector<Sphere>& spheres) {
  for (const auto& p : impl.sample_points) {
    int nearest = -1;
    const double gap = unionGap(p, spheres, nearest);
    if (gap > 0) spheres[static_cast<size_t>(nearest)].radius += gap;
  }
}

std::vector<Sphere> jointRefine(const LinkFitter::Impl& impl, const std::vector<Sphere>& start, int& evaluations,
                                double effort = 1.0) {
  const int k = static_cast<int>(start.size());
  std::vector<double> x(static_cast<size_t>(4 * k));
  for (int i = 0; i < k; ++i) {
    for (int d = 0; d < 3; ++d) x[static_cast<size_t>(3 * i + d)] = start[static_cast<size_t>(i)].center[d];
    x[static_cast<size_t>(3 * k + i)] = start[static_cast<size_t>(i)].radius;
  }
  JointObjective objective(impl, k);
  const unsigned dim = static_cast<unsigned>(x.size());
  std::vector<double> lower(dim), upper(dim);
  for (unsigned d = 0; d < dim; ++d) {
    const bool center = d < 3u * static_cast<unsigned>(k);
    lower[d] = center ? impl.box.min()[d % 3] : 0.0;
    upper[d] = center ? impl.box.max()[d % 3] : impl.scale;
    x[d] = std::clamp(x[d], lower[d], upper[d]);
  }
  // μ in 1/m: at μ the optimizer leaves gaps of about 1/(2μ); the last round's are ~5 µm.
  for (double mu : {1e2, 1e3, 1e4, 1e5}) {
    objective.mu = mu;
    nlopt_opt opt = nlopt_create(nloptJointAlgorithm(impl.options.joint), dim);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, nloptJointObjective, &objective);
    nlopt_set_maxeval(opt, std::max(20, static_cast<int>(effort * (60 + 10 * static_cast<int>(dim)))));
    nlopt_set_ftol_rel(opt, 1e-7);
    double value = 0;
    std::vector<double> trial = x;
    const nlopt_result result = nlopt_optimize(opt, trial.data(), &value);
    nlopt_destroy(opt);
    if (result > 0 || result == NLOPT_ROUNDOFF_LIMITED) x = trial;
  }
  evaluations += objective.evaluations;
  std::vector<Sphere> spheres(static_cast<size_t>(k));
  for (int i = 0; i < k; ++i) {
    spheres[static_cast<size_t>(i)].center = Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    spheres[static_cast<size_t>(i)].radius = x[static_cast<size_t>(3 * k + i)];
  }
  coverSamples(impl, spheres);
  return spheres;
}

std::vector<double> flatten(const std::vector<Sphere>& spheres) {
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
  return flatten(spheres);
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

  const Eigen::AlignedBox3d bounds = shape.bounds();
  const Eigen::Vector3d extent = bounds.sizes();
  impl.scale = std::max(extent.norm(), 1e-9);
  // Optimized unions stay close to the geometry; the padding catches what bulges out.
  const double padding = 0.15 * extent.maxCoeff() + 1e-6;
  impl.box = Eigen::AlignedBox3d(bounds.min() - Eigen::Vector3d::Constant(padding),
                                 bounds.max() + Eigen::Vector3d::Constant(padding));
  const Eigen::Vector3d size = impl.box.sizes();
  impl.cell = std::cbrt(size.prod() / static_cast<double>(std::max<size_t>(options.volume_points, 1000)));
  const Eigen::Vector3i cells = (size / impl.cell).array().ceil().cast<int>().max(1);
  impl.cell_volume = impl.cell * impl.cell * impl.cell;
  std::vector<Eigen::Vector3d> grid;
  grid.reserve(static_cast<size_t>(cells.prod()));
  for (int ix = 0; ix < cells.x(); ++ix)
    for (int iy = 0; iy < cells.y(); ++iy)
      for (int iz = 0; iz < cells.z(); ++iz)
        grid.push_back(impl.box.min() + impl.cell * Eigen::Vector3d(ix + 0.5, iy + 0.5, iz + 0.5));
  const std::vector<uint8_t> inside = geometry::insideMany(shape, grid);
  for (size_t j = 0; j < grid.size(); ++j)
    if (!inside[j]) impl.exterior.push(grid[j]);
}

LinkFitter::~LinkFitter() = default;
LinkFitter::LinkFitter(LinkFitter&&) noexcept = default;
LinkFitter& LinkFitter::operator=(LinkFitter&&) noexcept = default;

const std::vector<Eigen::Vector3d>& LinkFitter::samples() const { return impl_->sample_points; }
const geometry::MeshShape& LinkFitter::shape() const { return *impl_->shape; }

double LinkFitter::estimatedExcess(const std::vector<Sphere>& spheres) const {
  const std::vector<double> x = flatten(spheres);
  std::vector<double> r;
  for (const auto& s : spheres) r.push_back(s.radius);
  return exteriorVolume(*impl_, x.data(), r.data(), static_cast<int>(spheres.size()));
}

LinkFit LinkFitter::fit(int n, const std::vector<Sphere>* warm_start, double effort) const {
  const Impl& impl = *impl_;
  n = std::max(1, n);
  LinkFit result;
  if (impl.options.method == FitMethod::Cylinder) {
    result.spheres = cylinderModel(impl.cylinder, n);
    result.excess_volume = estimatedExcess(result.spheres);
    result.method = "cylinder";
    return result;
  }

  Objective objective(impl, n);
  std::vector<std::vector<double>> starts;
  starts.push_back(flatten(cylinderModel(impl.cylinder, n)));
  if (n > 1) starts.push_back(kMeansCenters(impl.sample_points, n, impl.options.seed));
  if (warm_start != nullptr && static_cast<int>(warm_start->size()) == n - 1 && n > 1)
    starts.push_back(splitStart(impl, *warm_start));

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
  {
    std::vector<double> x = best;
    const double value = refine(objective, x, impl.options.optimizer, budget / 2, step * 0.25);
    if (value < best_value) {
      best_value = value;
      best = x;
    }
  }

  RadiusSolver solver(impl.samples, n);
  const std::vector<double>& radii = solver.solve(best.data(), best.data() + 3 * n);
  for (int i = 0; i < n; ++i) {
    // A sphere that lost all its samples to its neighbours adds nothing: drop it.
    if (radii[static_cast<size_t>(i)] <= 0) continue;
    Sphere s;
    s.center = Eigen::Vector3d(best[3 * i], best[3 * i + 1], best[3 * i + 2]);
    s.radius = radii[static_cast<size_t>(i)];
    result.spheres.push_back(s);
  }
  result.excess_volume = estimatedExcess(result.spheres);
  result.evaluations = objective.evaluations;
  result.method = std::string("optimized (NLopt ") + centerOptimizerName(impl.options.optimizer);
  if (impl.options.joint != JointOptimizer::None) {
    std::vector<Sphere> joint = jointRefine(impl, result.spheres, result.evaluations, effort);
    joint.erase(std::remove_if(joint.begin(), joint.end(), [](const Sphere& s) { return s.radius <= 0; }), joint.end());
    const double joint_excess = estimatedExcess(joint);
    if (!joint.empty() && joint_excess < result.excess_volume) {
      result.spheres = std::move(joint);
      result.excess_volume = joint_excess;
    }
    result.method += std::string(" + ") + jointOptimizerName(impl.options.joint);
    // Spheres the optimizers emptied (their samples taken by neighbours) are wasted budget:
    // put them back where the surface is most spread out and refine again.
    if (static_cast<int>(result.spheres.size()) < n) {
      std::vector<Sphere> refilled = result.spheres;
      while (static_cast<int>(refilled.size()) < n) {
        const std::vector<double> centers = splitStart(impl, refilled);
        const int k = static_cast<int>(centers.size() / 3);
        RadiusSolver refill_solver(impl.samples, k);
        const std::vector<double>& r = refill_solver.solve(centers.data());
        refilled.clear();
        for (int i = 0; i < k; ++i)
          refilled.push_back({Eigen::Vector3d(centers[3 * i], centers[3 * i + 1], centers[3 * i + 2]), r[static_cast<size_t>(i)]});
      }
      refilled = jointRefine(impl, refilled, result.evaluations, effort);
      refilled.erase(std::remove_if(refilled.begin(), refilled.end(), [](const Sphere& s) { return s.radius <= 0; }),
                     refilled.end());
      const double refilled_excess = estimatedExcess(refilled);
      if (!refilled.empty() && refilled_excess < result.excess_volume) {
        result.spheres = std::move(refilled);
        result.excess_volume = refilled_excess;
      }
    }
  }
  result.method += ")";

  // The optimizer's cover is tight on its own samples; between them the union may dip
  // below the surface, and the certification will grow it. Grow it here for a second,
  // independent sample set, and keep the paper's cylinder model instead when the grown
  // set is no better: an optimized fit is never worse than the baseline.
  {
    const auto extra = coverageSamples(*impl.shape, 2 * impl.options.surface_samples, impl.options.seed ^ 0x51ED270B27FF3E1Dull);
    for (const auto& p : extra) {
      int nearest = -1;
      const double gap = unionGap(p, result.spheres, nearest);
      if (gap > 0) result.spheres[static_cast<size_t>(nearest)].radius += gap;
    }
    result.excess_volume = estimatedExcess(result.spheres);
    std::vector<Sphere> baseline = cylinderModel(impl.cylinder, n);
    const double baseline_excess = estimatedExcess(baseline);
    if (baseline_excess <= result.excess_volume) {
      result.spheres = std::move(baseline);
      result.excess_volume = baseline_excess;
      result.method = "optimized (cylinder model kept: no better fit found)";
    }
  }
  return result;
}

}  // namespace sg::fit
